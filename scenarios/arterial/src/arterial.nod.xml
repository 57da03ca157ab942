<?xml version="1.0" encoding="UTF-8"?>
<!-- arterial: 1.4 km, 2+2 lanes, three signalized junctions J1 J2 J3 (400 m apart).
     Each approach widens to 3 lanes 60 m before the stop line (K* nodes eastbound, L* westbound):
     lane 2 is a left-turn pocket separated by a solid line (no lane changes into or out of it).
     Cross streets: 1+1 lanes at J1 and J3, 2+2 lanes at J2. -->
<nodes>
    <node id="W" x="-300" y="0"/>
    <node id="K0" x="-60" y="0" type="priority"/>
    <node id="J1" x="0" y="0" type="traffic_light"/>
    <node id="L1" x="60" y="0" type="priority"/>
    <node id="K1" x="340" y="0" type="priority"/>
    <node id="J2" x="400" y="0" type="traffic_light"/>
    <node id="L2" x="460" y="0" type="priority"/>
    <node id="K2" x="740" y="0" type="priority"/>
    <node id="J3" x="800" y="0" type="traffic_light"/>
    <node id="L3" x="860" y="0" type="priority"/>
    <node id="E" x="1100" y="0"/>
    <node id="N1" x="0" y="250"/>
    <node id="S1" x="0" y="-250"/>
    <node id="N2" x="400" y="250"/>
    <node id="S2" x="400" y="-250"/>
    <node id="N3" x="800" y="250"/>
    <node id="S3" x="800" y="-250"/>
</nodes>
