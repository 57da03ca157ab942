<?xml version="1.0" encoding="UTF-8"?>
<!-- default: small urban grid, 3 x 3 inner junctions, 250 m x 200 m blocks.
     Row 2 (y=200) is a 3+3 lane arterial with traffic lights at A2, B2, C2;
     all other inner junctions are priority junctions.
     p_* nodes mark the start of 50 m approach zones with lane-change bans. -->
<nodes>
    <!-- inner junctions: columns A B C (x = 0, 250, 500), rows 1 2 3 (y = 0, 200, 400) -->
    <node id="A1" x="0"   y="0"   type="priority"/>
    <node id="B1" x="250" y="0"   type="priority"/>
    <node id="C1" x="500" y="0"   type="priority"/>
    <node id="A2" x="0"   y="200" type="traffic_light"/>
    <node id="B2" x="250" y="200" type="traffic_light"/>
    <node id="C2" x="500" y="200" type="traffic_light"/>
    <node id="A3" x="0"   y="400" type="priority"/>
    <node id="B3" x="250" y="400" type="priority"/>
    <node id="C3" x="500" y="400" type="priority"/>

    <!-- fringe (dead ends), 150 m outside the grid -->
    <node id="WA1" x="-150" y="0"/>
    <node id="WA2" x="-150" y="200"/>
    <node id="WA3" x="-150" y="400"/>
    <node id="EC1" x="650"  y="0"/>
    <node id="EC2" x="650"  y="200"/>
    <node id="EC3" x="650"  y="400"/>
    <node id="SA1" x="0"    y="-150"/>
    <node id="SB1" x="250"  y="-150"/>
    <node id="SC1" x="500"  y="-150"/>
    <node id="NA3" x="0"    y="550"/>
    <node id="NB3" x="250"  y="550"/>
    <node id="NC3" x="500"  y="550"/>

    <!-- approach-zone nodes on the arterial, 50 m before B2 -->
    <node id="pA2B2" x="200" y="200" type="priority"/>
    <node id="pC2B2" x="300" y="200" type="priority"/>
</nodes>
