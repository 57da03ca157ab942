<?xml version="1.0" encoding="UTF-8"?>
<!-- mixed_classes: 3 x 2 grid (250 m x 200 m). Rows are streets with 2 car lanes plus a bike lane
     (typ bikeLaneWidth), columns are shared 1+1 lane residential streets. M21 is signalized. -->
<nodes>
    <node id="M11" x="0" y="0" type="priority"/>
    <node id="M12" x="0" y="200" type="priority"/>
    <node id="M21" x="250" y="0" type="traffic_light"/>
    <node id="M22" x="250" y="200" type="priority"/>
    <node id="M31" x="500" y="0" type="priority"/>
    <node id="M32" x="500" y="200" type="priority"/>
    <node id="W1" x="-200" y="0"/>
    <node id="E1" x="700" y="0"/>
    <node id="W2" x="-200" y="200"/>
    <node id="E2" x="700" y="200"/>
    <node id="S1" x="0" y="-200"/>
    <node id="N1" x="0" y="400"/>
    <node id="S2" x="250" y="-200"/>
    <node id="N2" x="250" y="400"/>
    <node id="S3" x="500" y="-200"/>
    <node id="N3" x="500" y="400"/>
</nodes>
