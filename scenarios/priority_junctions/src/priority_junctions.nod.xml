<?xml version="1.0" encoding="UTF-8"?>
<!-- priority_junctions: unsignalized junctions only.
     Main road y=0 (2+2 lanes, priority 3), upper road y=250 (1+1, priority 2),
     three side streets (1+1, priority 1).  Q3 has a stop sign on the side street. -->
<nodes>
    <node id="P1" x="0"   y="0"   type="priority"/>       <!-- X: main x side -->
    <node id="P2" x="250" y="0"   type="priority"/>       <!-- T: side street from the north -->
    <node id="P3" x="500" y="0"   type="priority"/>       <!-- X: main x side -->
    <node id="Q1" x="0"   y="250" type="priority"/>       <!-- X: upper x side -->
    <node id="Q2" x="250" y="250" type="priority"/>       <!-- X: upper x side -->
    <node id="Q3" x="500" y="250" type="priority_stop"/>  <!-- T: stop sign on the side street -->

    <node id="W"  x="-300" y="0"/>
    <node id="E"  x="800"  y="0"/>
    <node id="S1" x="0"    y="-250"/>
    <node id="S3" x="500"  y="-250"/>
    <node id="QW" x="-250" y="250"/>
    <node id="N2" x="250"  y="450"/>
    <node id="QE" x="750"  y="250"/>
</nodes>
