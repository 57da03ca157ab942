<?xml version="1.0" encoding="UTF-8"?>
<!-- bus_lanes: 1.5 km avenue, 3 lanes per direction, lane 0 (kerb side) is a bus lane.
     B1, B2 and B3 are signalized; cross streets are 1+1 lanes. -->
<nodes>
    <node id="W"  x="-250" y="0"/>
    <node id="B1" x="0"    y="0" type="traffic_light"/>
    <node id="B2" x="500"  y="0" type="traffic_light"/>
    <node id="B3" x="1000" y="0" type="traffic_light"/>
    <node id="E"  x="1250" y="0"/>
    <node id="N1" x="0"    y="250"/>
    <node id="S1" x="0"    y="-250"/>
    <node id="N2" x="500"  y="250"/>
    <node id="S2" x="500"  y="-250"/>
    <node id="N3" x="1000" y="250"/>
    <node id="S3" x="1000" y="-250"/>
</nodes>
