<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 01:27:58 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="lh.nod.xml"/>
        <edge-files value="lh.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/tests/maps/data/three_lane_lefthand.net.xml"/>
    </output>

    <processing>
        <lefthand value="true"/>
    </processing>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" lefthand="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,-0.00" convBoundary="0.00,-0.00,200.00,-0.00" origBoundary="0.00,0.00,200.00,0.00" projParameter="!"/>

    <edge id=":b_0" function="internal">
        <lane id=":b_0_0" index="0" speed="13.89" length="3.00" shape="98.50,8.00 101.50,8.00"/>
        <lane id=":b_0_1" index="1" speed="13.89" length="3.00" shape="98.50,4.80 101.50,4.80"/>
        <lane id=":b_0_2" index="2" speed="13.89" length="3.00" shape="98.50,1.60 101.50,1.60"/>
    </edge>

    <edge id="ab" from="a" to="b" priority="-1">
        <lane id="ab_0" index="0" speed="13.89" length="98.50" shape="0.00,8.00 98.50,8.00"/>
        <lane id="ab_1" index="1" speed="13.89" length="98.50" shape="0.00,4.80 98.50,4.80" changeLeft="emergency"/>
        <lane id="ab_2" index="2" speed="13.89" length="98.50" shape="0.00,1.60 98.50,1.60" changeRight="emergency"/>
    </edge>
    <edge id="ba" from="b" to="a" priority="-1">
        <lane id="ba_0" index="0" speed="13.89" length="98.50" shape="98.50,-8.00 0.00,-8.00"/>
        <lane id="ba_1" index="1" speed="13.89" length="98.50" shape="98.50,-4.80 0.00,-4.80"/>
        <lane id="ba_2" index="2" speed="13.89" length="98.50" shape="98.50,-1.60 0.00,-1.60"/>
    </edge>
    <edge id="bc" from="b" to="c" priority="-1">
        <lane id="bc_0" index="0" speed="13.89" length="98.50" shape="101.50,8.00 200.00,8.00"/>
        <lane id="bc_1" index="1" speed="13.89" length="98.50" shape="101.50,4.80 200.00,4.80"/>
        <lane id="bc_2" index="2" speed="13.89" length="98.50" shape="101.50,1.60 200.00,1.60"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="-0.00" incLanes="ba_0 ba_1 ba_2" intLanes="" shape="0.00,-0.00 0.00,-9.60 0.00,-0.00"/>
    <junction id="b" type="priority" x="100.00" y="-0.00" incLanes="ab_0 ab_1 ab_2" intLanes=":b_0_0 :b_0_1 :b_0_2" shape="101.50,-0.00 101.50,9.60 98.50,9.60 98.50,-9.60">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="c" type="dead_end" x="200.00" y="-0.00" incLanes="bc_0 bc_1 bc_2" intLanes="" shape="200.00,9.60 200.00,-0.00"/>

    <connection from="ab" to="bc" fromLane="0" toLane="0" via=":b_0_0" dir="s" state="M"/>
    <connection from="ab" to="bc" fromLane="1" toLane="1" via=":b_0_1" dir="s" state="M"/>
    <connection from="ab" to="bc" fromLane="2" toLane="2" via=":b_0_2" dir="s" state="M"/>

    <connection from=":b_0" to="bc" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":b_0" to="bc" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":b_0" to="bc" fromLane="2" toLane="2" dir="s" state="M"/>

</net>
