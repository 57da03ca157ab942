<?xml version="1.0" encoding="UTF-8"?>
<!-- highway_ramps: one carriageway, 3 lanes at 120 km/h, 3.5 km.
     On-ramp joins at m1 onto a 250 m acceleration lane (m1-m2, 4 lanes, lane 0 ends);
     a 200 m deceleration lane (d1-d2, 4 lanes) leads to the off-ramp at d2. -->
<nodes>
    <node id="w"    x="0"    y="0"/>
    <node id="m1"   x="1000" y="0"    type="priority"/>
    <node id="m2"   x="1250" y="0"    type="priority"/>
    <node id="d1"   x="2250" y="0"    type="priority"/>
    <node id="d2"   x="2450" y="0"    type="priority"/>
    <node id="e"    x="3500" y="0"/>
    <node id="on0"  x="500"  y="-120"/>
    <node id="off1" x="2950" y="-120"/>
</nodes>
