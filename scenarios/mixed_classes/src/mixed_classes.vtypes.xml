<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <vType id="car"        vClass="passenger"  length="4.5"  minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedDev="0.1"/>
    <vType id="truck"      vClass="truck"      length="12.0" minGap="3.0" accel="1.1" decel="4.0" sigma="0.5" speedDev="0.05" maxSpeed="22.22"/>
    <vType id="motorcycle" vClass="motorcycle" length="2.2"  minGap="1.5" accel="4.0" decel="7.0" sigma="0.5" speedDev="0.1" width="0.9"/>
    <vType id="bicycle"    vClass="bicycle"    length="1.6"  minGap="0.5" accel="1.2" decel="3.0" sigma="0.5" speedDev="0.1" maxSpeed="5.5" width="0.65"/>
</additional>
