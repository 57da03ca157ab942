<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car" vClass="passenger" length="4.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
</additional>
