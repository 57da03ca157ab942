<?xml version="1.0" encoding="UTF-8"?>
<!-- lefthand: built with the netconvert option lefthand (drive on the left, lane 0 is the left-most lane).
     H1 signalized X, H2 priority T, H3 and H4 priority X; main road H1-H2 has 2 lanes per direction. -->
<nodes>
    <node id="H1"  x="0"    y="0"   type="traffic_light"/>
    <node id="H2"  x="300"  y="0"   type="priority"/>
    <node id="H3"  x="300"  y="250" type="priority"/>
    <node id="H4"  x="0"    y="250" type="priority"/>
    <node id="HW"  x="-250" y="0"/>
    <node id="HS1" x="0"    y="-250"/>
    <node id="HE"  x="600"  y="0"/>
    <node id="HN3" x="300"  y="450"/>
    <node id="HE3" x="550"  y="250"/>
    <node id="HN4" x="0"    y="450"/>
    <node id="HW4" x="-250" y="250"/>
</nodes>
