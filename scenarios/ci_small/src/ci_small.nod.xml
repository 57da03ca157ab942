<?xml version="1.0" encoding="UTF-8"?>
<!-- ci_small: one signalized X junction, 2+2 lane east-west road, 1+1 lane north-south road. -->
<nodes>
    <node id="C"  x="0"    y="0" type="traffic_light"/>
    <node id="CW" x="-200" y="0"/>
    <node id="CE" x="200"  y="0"/>
    <node id="CN" x="0"    y="200"/>
    <node id="CS" x="0"    y="-200"/>
</nodes>
