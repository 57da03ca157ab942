<?xml version="1.0" encoding="UTF-8"?>
<!-- roundabout: single-lane ring (radius 30 m, counter-clockwise) with four 1+1 lane arms of 250 m;
     the ring has priority (declared with <roundabout> in the edge file). -->
<nodes>
    <node id="RE" x="30.00" y="0.00" type="priority"/>
    <node id="RN" x="0.00" y="30.00" type="priority"/>
    <node id="RW" x="-30.00" y="0.00" type="priority"/>
    <node id="RS" x="0.00" y="-30.00" type="priority"/>
    <node id="AE" x="250.00" y="0.00"/>
    <node id="AN" x="0.00" y="250.00"/>
    <node id="AW" x="-250.00" y="0.00"/>
    <node id="AS" x="0.00" y="-250.00"/>
</nodes>
