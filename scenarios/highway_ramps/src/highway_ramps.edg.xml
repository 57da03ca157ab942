<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="hw0"    from="w"   to="m1"   type="motorway"/>
    <!-- acceleration lane: lane 0 is the continuation of the on-ramp and ends at m2 -->
    <edge id="hw1"    from="m1"  to="m2"   type="motorway" numLanes="4"/>
    <edge id="hw2"    from="m2"  to="d1"   type="motorway"/>
    <!-- deceleration lane: lane 0 only leads to the off-ramp -->
    <edge id="hw3"    from="d1"  to="d2"   type="motorway" numLanes="4"/>
    <edge id="hw4"    from="d2"  to="e"    type="motorway"/>
    <edge id="on_ramp"  from="on0" to="m1"   type="ramp" shape="500,-120 850,-22 950,-10.5 1000,-9.6"/>
    <edge id="off_ramp" from="d2"  to="off1" type="ramp" shape="2450,-9.6 2500,-10.5 2600,-22 2950,-120"/>
</edges>
