<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car"   vClass="passenger" length="4.5"  minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1" maxSpeed="44.44"/>
    <vType id="truck" vClass="truck"     length="16.5" minGap="3.0" accel="1.0" decel="4.0" sigma="0.5" speedDev="0.05" maxSpeed="25.0"/>
</additional>
