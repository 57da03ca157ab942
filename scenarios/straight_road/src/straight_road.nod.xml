<?xml version="1.0" encoding="UTF-8"?>
<!-- straight_road: one straight 1.5 km single-lane edge, no junctions in between -->
<nodes>
    <node id="start" x="0"    y="0"/>
    <node id="end"   x="1500" y="0"/>
</nodes>
