<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car" vClass="passenger" length="4.5"  minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <vType id="bus" vClass="bus"       length="12.0" minGap="3.0" accel="1.2" decel="4.0" sigma="0.5" speedDev="0.05" maxSpeed="16.67" guiShape="bus"/>
</additional>
