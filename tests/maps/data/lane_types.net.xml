<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 01:28:05 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ty.nod.xml"/>
        <edge-files value="ty.edg.xml"/>
    </input>

    <output>
        <output-file value="/work/main/tests/maps/data/lane_types.net.xml"/>
    </output>

    <pedestrian>
        <walkingareas value="true"/>
    </pedestrian>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,100.00,50.00" origBoundary="0.00,0.00,100.00,50.00" projParameter="!"/>

    <edge id=":a_w0" function="walkingarea">
        <lane id=":a_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="0.00,-7.90 0.00,-9.90 0.00,0.00 0.00,-3.20"/>
    </edge>
    <edge id=":b_w0" function="walkingarea">
        <lane id=":b_w0_0" index="0" allow="pedestrian" speed="1.00" length="0.10" width="3.20" shape="100.00,-3.20 100.00,0.00 100.00,-9.90 100.00,-7.90"/>
    </edge>
    <edge id="road" from="a" to="b" priority="-1">
        <lane id="road_0" index="0" allow="pedestrian" speed="13.89" length="100.00" width="2.00" shape="0.00,-8.90 100.00,-8.90"/>
        <lane id="road_1" index="1" allow="bicycle" speed="13.89" length="100.00" width="1.50" shape="0.00,-7.15 100.00,-7.15"/>
        <lane id="road_2" index="2" allow="taxi bus coach" speed="13.89" length="100.00" shape="0.00,-4.80 100.00,-4.80"/>
        <lane id="road_3" index="3" speed="13.89" length="100.00" shape="0.00,-1.60 100.00,-1.60"/>
    </edge>
    <edge id="tracks" from="c" to="d" priority="-1">
        <lane id="tracks_0" index="0" allow="rail" speed="30.00" length="100.00" shape="0.00,48.40 100.00,48.40"/>
    </edge>

    <junction id="a" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.90"/>
    <junction id="b" type="dead_end" x="100.00" y="0.00" incLanes="road_0 road_1 road_2 road_3" intLanes="" shape="100.00,-9.90 100.00,0.00"/>
    <junction id="c" type="dead_end" x="0.00" y="50.00" incLanes="" intLanes="" shape="0.00,50.00 0.00,46.80"/>
    <junction id="d" type="dead_end" x="100.00" y="50.00" incLanes="tracks_0" intLanes="" shape="100.00,46.80 100.00,50.00"/>

    <connection from=":a_w0" to="road" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="road" to=":b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
