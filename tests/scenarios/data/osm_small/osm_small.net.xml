<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 01:49:27 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <osm-files value="osm_small.osm"/>
    </input>

    <output>
        <output-file value="osm_small.net.xml"/>
    </output>

    <projection>
        <proj.utm value="true"/>
    </projection>

    <processing>
        <geometry.remove value="true"/>
    </processing>

    <ramp_guessing>
        <ramps.guess value="true"/>
    </ramp_guessing>

    <junctions>
        <junctions.join value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="-391438.80,-5819959.44" convBoundary="0.00,0.00,613.07,338.16" origBoundary="13.400000,52.519000,13.409000,52.522000" projParameter="+proj=utm +zone=33 +ellps=WGS84 +datum=WGS84 +units=m +no_defs"/>

    <type id="highway.bridleway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.bus_guideway" priority="1" numLanes="1" speed="27.78" allow="bus" oneway="1"/>
    <type id="highway.cycleway" priority="1" numLanes="1" speed="5.56" allow="bicycle" oneway="0" width="1.00"/>
    <type id="highway.footway" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.ford" priority="1" numLanes="1" speed="2.78" allow="army" oneway="0"/>
    <type id="highway.living_street" priority="2" numLanes="1" speed="2.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.motorway" priority="14" numLanes="2" speed="39.44" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.motorway_link" priority="9" numLanes="1" speed="22.22" allow="private emergency authority army vip passenger hov taxi bus coach delivery truck trailer motorcycle evehicle custom1 custom2" oneway="1"/>
    <type id="highway.path" priority="1" numLanes="1" speed="5.56" allow="pedestrian bicycle" oneway="0" width="2.00"/>
    <type id="highway.pedestrian" priority="1" numLanes="1" speed="2.78" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.primary" priority="12" numLanes="2" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.primary_link" priority="7" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.raceway" priority="15" numLanes="2" speed="83.33" allow="vip" oneway="0"/>
    <type id="highway.residential" priority="3" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary" priority="11" numLanes="1" speed="27.78" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.secondary_link" priority="6" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.service" priority="1" numLanes="1" speed="5.56" allow="pedestrian delivery bicycle" oneway="0"/>
    <type id="highway.stairs" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.step" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.steps" priority="1" numLanes="1" speed="1.39" allow="pedestrian" oneway="1" width="2.00"/>
    <type id="highway.tertiary" priority="10" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.tertiary_link" priority="5" numLanes="1" speed="22.22" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.track" priority="1" numLanes="1" speed="5.56" allow="pedestrian motorcycle moped bicycle" oneway="0"/>
    <type id="highway.trunk" priority="13" numLanes="2" speed="27.78" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.trunk_link" priority="8" numLanes="1" speed="22.22" disallow="pedestrian bicycle tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unclassified" priority="4" numLanes="1" speed="13.89" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="highway.unsurfaced" priority="1" numLanes="1" speed="8.33" disallow="tram rail_urban rail rail_electric rail_fast ship" oneway="0"/>
    <type id="railway.highspeed" priority="21" numLanes="1" speed="69.44" allow="rail_fast" oneway="1"/>
    <type id="railway.light_rail" priority="19" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.preserved" priority="16" numLanes="1" speed="27.78" allow="rail" oneway="1"/>
    <type id="railway.rail" priority="20" numLanes="1" speed="44.44" allow="rail" oneway="1"/>
    <type id="railway.subway" priority="18" numLanes="1" speed="27.78" allow="rail_urban" oneway="1"/>
    <type id="railway.tram" priority="17" numLanes="1" speed="13.89" allow="tram" oneway="1"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="2.50,177.44 1.28,176.67 0.87,175.87 1.25,175.07 2.43,174.24"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="211.29,338.13 210.52,339.35 209.73,339.76 208.92,339.38 208.09,338.20"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="6.20" shape="202.01,63.24 201.87,57.05"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="6.20" shape="205.07,56.98 205.21,63.17"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" allow="rail" speed="44.44" length="9.40" shape="198.84,60.21 208.24,60.01"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="200.71,4.53 201.48,3.32 202.27,2.90 203.08,3.28 203.91,4.46"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="204.63,181.76 204.23,179.32 203.14,177.60 201.36,176.59 198.91,176.29"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="20.80" shape="204.63,181.76 204.17,160.97"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="16.85" shape="204.63,181.76 205.06,176.50 206.63,172.72 209.33,170.41 213.16,169.57"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="204.63,181.76 205.40,180.55 206.19,180.13 207.00,180.51 207.83,181.69"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="213.30,175.97 210.86,176.37 209.14,177.46 208.12,179.24 207.83,181.69"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="213.30,175.97 198.91,176.29"/>
        <lane id=":2_5_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="213.23,172.77 198.84,173.09"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="3.71" shape="213.23,172.77 209.58,172.14"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="213.23,172.77 212.02,172.00"/>
    </edge>
    <edge id=":2_18" function="internal">
        <lane id=":2_18_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="13.14" shape="209.58,172.14 209.37,172.11 206.57,169.92 204.84,166.21 204.17,160.97"/>
    </edge>
    <edge id=":2_19" function="internal">
        <lane id=":2_19_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="212.02,172.00 211.60,171.21 211.98,170.40 213.16,169.57"/>
    </edge>
    <edge id=":2_9" function="internal">
        <lane id=":2_9_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="207.37,160.90 207.77,163.34 208.86,165.07 210.63,166.08 213.09,166.37"/>
    </edge>
    <edge id=":2_10" function="internal">
        <lane id=":2_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="20.80" shape="207.37,160.90 207.83,181.69"/>
    </edge>
    <edge id=":2_11" function="internal">
        <lane id=":2_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="16.85" shape="207.37,160.90 206.94,166.16 205.37,169.94 202.67,172.26 198.84,173.09"/>
    </edge>
    <edge id=":2_12" function="internal">
        <lane id=":2_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="207.37,160.90 206.60,162.12 205.80,162.53 205.00,162.15 204.17,160.97"/>
    </edge>
    <edge id=":2_13" function="internal">
        <lane id=":2_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="198.69,166.69 201.14,166.29 202.86,165.20 203.87,163.43 204.17,160.97"/>
    </edge>
    <edge id=":2_14" function="internal">
        <lane id=":2_14_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="198.69,166.69 213.09,166.37"/>
        <lane id=":2_14_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="14.40" shape="198.77,169.89 213.16,169.57"/>
    </edge>
    <edge id=":2_16" function="internal">
        <lane id=":2_16_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="3.71" shape="198.77,169.89 202.42,170.52"/>
    </edge>
    <edge id=":2_17" function="internal">
        <lane id=":2_17_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="198.77,169.89 199.98,170.66"/>
    </edge>
    <edge id=":2_20" function="internal">
        <lane id=":2_20_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.67" length="13.14" shape="202.42,170.52 202.63,170.56 205.43,172.74 207.16,176.46 207.83,181.69"/>
    </edge>
    <edge id=":2_21" function="internal">
        <lane id=":2_21_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="199.98,170.66 200.40,171.46 200.02,172.26 198.84,173.09"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="409.76,177.23 409.36,174.79 408.27,173.06 406.50,172.05 404.04,171.75"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="20.80" shape="409.76,177.23 409.30,156.43"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.10" length="14.57" shape="409.76,177.23 410.00,171.97 410.96,168.20 412.66,165.91 415.10,165.11"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.20" shape="415.24,171.51 404.04,171.75"/>
        <lane id=":3_3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.20" shape="415.17,168.31 403.97,168.56"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.10" length="2.37" shape="415.17,168.31 412.89,167.66"/>
    </edge>
    <edge id=":3_6" function="internal">
        <lane id=":3_6_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="415.17,168.31 413.95,167.54"/>
    </edge>
    <edge id=":3_11" function="internal">
        <lane id=":3_11_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.10" length="12.20" shape="412.89,167.66 412.70,167.61 410.90,165.40 409.77,161.68 409.30,156.43"/>
    </edge>
    <edge id=":3_12" function="internal">
        <lane id=":3_12_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="413.95,167.54 413.53,166.74 413.91,165.94 415.10,165.11"/>
    </edge>
    <edge id=":3_7" function="internal">
        <lane id=":3_7_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="6.51" length="9.03" shape="403.83,162.16 406.27,161.75 408.00,160.66 409.01,158.89 409.30,156.43"/>
    </edge>
    <edge id=":3_8" function="internal">
        <lane id=":3_8_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.20" shape="403.83,162.16 415.03,161.91"/>
        <lane id=":3_8_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="11.20" shape="403.90,165.36 415.10,165.11"/>
    </edge>
    <edge id=":3_10" function="internal">
        <lane id=":3_10_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="1.44" shape="403.90,165.36 405.12,166.13"/>
    </edge>
    <edge id=":3_13" function="internal">
        <lane id=":3_13_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="3.23" shape="405.12,166.13 405.53,166.92 405.15,167.73 403.97,168.56"/>
    </edge>
    <edge id=":31_0" function="internal">
        <lane id=":31_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="310.37,173.82 305.37,173.93"/>
        <lane id=":31_0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="310.30,170.63 305.30,170.74"/>
    </edge>
    <edge id=":31_2" function="internal">
        <lane id=":31_2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="305.16,164.34 310.16,164.23"/>
        <lane id=":31_2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="5.00" shape="305.23,167.54 310.23,167.43"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="3.65" length="4.67" shape="613.03,160.74 614.25,161.52 614.67,162.31 614.28,163.12 613.10,163.94"/>
    </edge>

    <edge id="-100#0" from="2" to="1" priority="12" type="highway.primary">
        <lane id="-100#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="196.38" shape="198.91,176.29 2.57,180.64"/>
        <lane id="-100#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="196.38" shape="198.84,173.09 2.50,177.44"/>
    </edge>
    <edge id="-100#1" from="31" to="2" priority="12" type="highway.primary">
        <lane id="-100#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.09" shape="305.37,173.93 213.30,175.97"/>
        <lane id="-100#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.09" shape="305.30,170.74 213.23,172.77"/>
    </edge>
    <edge id="-100#2" from="3" to="31" priority="12" type="highway.primary">
        <lane id="-100#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.69" shape="404.04,171.75 310.37,173.82"/>
        <lane id="-100#2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.69" shape="403.97,168.56 310.30,170.63"/>
    </edge>
    <edge id="-100#3" from="4" to="3" priority="12" type="highway.primary">
        <lane id="-100#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="197.98" shape="613.17,167.14 415.24,171.51"/>
        <lane id="-100#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="197.98" shape="613.10,163.94 415.17,168.31"/>
    </edge>
    <edge id="-101#0" from="2" to="10" priority="3" type="highway.residential">
        <lane id="-101#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="156.47" shape="207.83,181.69 211.29,338.13"/>
    </edge>
    <edge id="-101#1" from="11" to="2" priority="3" type="highway.residential">
        <lane id="-101#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="97.75" shape="205.21,63.17 207.37,160.90"/>
    </edge>
    <edge id="-101#2" from="12" to="11" priority="3" type="highway.residential">
        <lane id="-101#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="52.52" shape="203.91,4.46 205.07,56.98"/>
    </edge>
    <edge id="100#0" from="1" to="2" priority="12" type="highway.primary">
        <lane id="100#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="196.38" shape="2.36,171.04 198.69,166.69"/>
        <lane id="100#0_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="196.38" shape="2.43,174.24 198.77,169.89"/>
    </edge>
    <edge id="100#1" from="2" to="31" priority="12" type="highway.primary">
        <lane id="100#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.09" shape="213.09,166.37 305.16,164.34"/>
        <lane id="100#1_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="92.09" shape="213.16,169.57 305.23,167.54"/>
    </edge>
    <edge id="100#2" from="31" to="3" priority="12" type="highway.primary">
        <lane id="100#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.69" shape="310.16,164.23 403.83,162.16"/>
        <lane id="100#2_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="93.69" shape="310.23,167.43 403.90,165.36"/>
    </edge>
    <edge id="100#3" from="3" to="4" priority="12" type="highway.primary">
        <lane id="100#3_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="197.98" shape="415.03,161.91 612.96,157.54"/>
        <lane id="100#3_1" index="1" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="197.98" shape="415.10,165.11 613.03,160.74"/>
    </edge>
    <edge id="101#0" from="10" to="2" priority="3" type="highway.residential">
        <lane id="101#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="156.47" shape="208.09,338.20 204.63,181.76"/>
    </edge>
    <edge id="101#1" from="2" to="11" priority="3" type="highway.residential">
        <lane id="101#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="97.75" shape="204.17,160.97 202.01,63.24"/>
    </edge>
    <edge id="101#2" from="11" to="12" priority="3" type="highway.residential">
        <lane id="101#2_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="8.33" length="52.52" shape="201.87,57.05 200.71,4.53"/>
    </edge>
    <edge id="102#0" from="20" to="3" priority="3" type="highway.residential" spreadType="center">
        <lane id="102#0_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="156.47" shape="413.22,333.66 409.76,177.23"/>
    </edge>
    <edge id="102#1" from="3" to="21" priority="3" type="highway.residential" spreadType="center">
        <lane id="102#1_0" index="0" disallow="tram rail_urban rail rail_electric rail_fast ship" speed="13.89" length="156.47" shape="409.30,156.43 405.85,0.00"/>
    </edge>
    <edge id="103#0" from="30" to="31" priority="1" type="highway.footway" spreadType="center">
        <lane id="103#0_0" index="0" allow="pedestrian" speed="2.78" length="103.35" width="2.00" shape="310.22,280.30 307.94,176.98"/>
    </edge>
    <edge id="103#1" from="31" to="32" priority="1" type="highway.footway" spreadType="center">
        <lane id="103#1_0" index="0" allow="pedestrian" speed="2.78" length="103.35" width="2.00" shape="307.59,161.18 305.31,57.86"/>
    </edge>
    <edge id="104#0" from="40" to="11" priority="20" type="railway.rail" spreadType="center">
        <lane id="104#0_0" index="0" allow="rail" speed="44.44" length="198.89" shape="-0.00,64.62 198.84,60.21"/>
    </edge>
    <edge id="104#1" from="11" to="41" priority="20" type="railway.rail" spreadType="center">
        <lane id="104#1_0" index="0" allow="rail" speed="44.44" length="402.48" shape="208.24,60.01 610.62,51.12"/>
    </edge>

    <tlLogic id="3" type="static" programID="0" offset="0">
        <phase duration="42" state="rrrGGggGGGg"/>
        <phase duration="3"  state="rrryyyyyyyy"/>
        <phase duration="42" state="GGGrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrrrrrr"/>
    </tlLogic>

    <junction id="1" type="priority" x="2.47" y="175.84" incLanes="-100#0_0 -100#0_1" intLanes=":1_0_0" shape="2.47,175.84 2.61,182.24 2.47,175.84">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="10" type="priority" x="209.69" y="338.16" incLanes="-101#0_0" intLanes=":10_0_0" shape="209.69,338.16 212.89,338.09 209.69,338.16">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="11" type="rail_crossing" x="203.54" y="60.11" incLanes="101#1_0 -101#2_0 104#0_0" intLanes=":11_0_0 :11_1_0 :11_2_0" shape="200.41,63.28 206.81,63.14 206.95,62.30 207.16,62.01 207.44,61.79 207.82,61.66 208.27,61.61 208.20,58.41 207.37,58.26 207.07,58.06 206.85,57.77 206.72,57.40 206.67,56.94 200.27,57.08 200.12,57.92 199.92,58.21 199.63,58.43 199.26,58.56 198.80,58.61 198.88,61.81 199.71,61.96 200.01,62.16 200.22,62.45 200.36,62.82">
        <request index="0" response="100" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="000" foes="011" cont="0"/>
    </junction>
    <junction id="12" type="priority" x="202.31" y="4.50" incLanes="101#2_0" intLanes=":12_0_0" shape="202.31,4.50 199.11,4.57 202.31,4.50">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="206.00" y="171.33" incLanes="101#0_0 -100#1_0 -100#1_1 -101#1_0 100#0_0 100#0_1" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_5_1 :2_18_0 :2_19_0 :2_9_0 :2_10_0 :2_11_0 :2_12_0 :2_13_0 :2_14_0 :2_14_1 :2_20_0 :2_21_0" shape="203.03,181.80 209.43,181.66 209.82,179.43 210.36,178.64 211.13,178.06 212.12,177.71 213.34,177.57 213.06,164.77 210.82,164.38 210.03,163.84 209.46,163.07 209.11,162.08 208.97,160.86 202.57,161.00 202.17,163.24 201.64,164.03 200.87,164.60 199.88,164.95 198.66,165.09 198.94,177.89 201.17,178.28 201.96,178.82 202.54,179.59 202.89,180.58">
        <request index="0"  response="000000000001100000" foes="000000000001100000" cont="0"/>
        <request index="1"  response="011110000011100000" foes="011111100011100000" cont="0"/>
        <request index="2"  response="011100010011100000" foes="011100010111100000" cont="0"/>
        <request index="3"  response="010000010000010000" foes="010000010000010000" cont="0"/>
        <request index="4"  response="000000000000000000" foes="010000010000001000" cont="0"/>
        <request index="5"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="6"  response="000000000000000000" foes="110000110000000111" cont="0"/>
        <request index="7"  response="001110000000000000" foes="001111110000000110" cont="1"/>
        <request index="8"  response="001100000000000100" foes="001100000000000100" cont="1"/>
        <request index="9"  response="001100000000000000" foes="001100000000000000" cont="0"/>
        <request index="10" response="011100000011110000" foes="011100000011111100" cont="0"/>
        <request index="11" response="011100000011100010" foes="111100000011100010" cont="0"/>
        <request index="12" response="000010000010000010" foes="000010000010000010" cont="0"/>
        <request index="13" response="000000000000000000" foes="000001000010000010" cont="0"/>
        <request index="14" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="15" response="000000000000000000" foes="000000111110000110" cont="0"/>
        <request index="16" response="000000000001110000" foes="000000110001111110" cont="1"/>
        <request index="17" response="000000100001100000" foes="000000100001100000" cont="1"/>
    </junction>
    <junction id="20" type="dead_end" x="413.22" y="333.66" incLanes="" intLanes="" shape="414.82,333.63 411.62,333.70"/>
    <junction id="21" type="dead_end" x="405.85" y="0.00" incLanes="102#1_0" intLanes="" shape="404.25,0.04 407.45,-0.04"/>
    <junction id="3" type="traffic_light" x="409.53" y="166.83" incLanes="102#0_0 -100#3_0 -100#3_1 100#2_0 100#2_1" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_3_0 :3_3_1 :3_11_0 :3_12_0 :3_7_0 :3_8_0 :3_8_1 :3_13_0" shape="408.16,177.27 411.36,177.19 411.76,174.96 412.30,174.17 413.06,173.60 414.05,173.25 415.27,173.11 414.99,160.31 412.76,159.92 411.97,159.38 411.40,158.61 411.04,157.62 410.90,156.40 407.70,156.47 407.31,158.70 406.77,159.49 406.01,160.06 405.01,160.42 403.79,160.56 404.08,173.35 406.31,173.75 407.10,174.29 407.67,175.05 408.03,176.05">
        <request index="0"  response="00000011000" foes="00000011000" cont="0"/>
        <request index="1"  response="01110111000" foes="01110111000" cont="0"/>
        <request index="2"  response="01100111000" foes="01101111000" cont="0"/>
        <request index="3"  response="00000000000" foes="10000000111" cont="0"/>
        <request index="4"  response="00000000000" foes="10000000111" cont="0"/>
        <request index="5"  response="01110000000" foes="01110000110" cont="1"/>
        <request index="6"  response="01100000100" foes="01100000100" cont="1"/>
        <request index="7"  response="00000000000" foes="00000100010" cont="0"/>
        <request index="8"  response="00000000000" foes="00001100110" cont="0"/>
        <request index="9"  response="00000000000" foes="00001100110" cont="0"/>
        <request index="10" response="00000011000" foes="00000011000" cont="1"/>
    </junction>
    <junction id="30" type="dead_end" x="310.22" y="280.30" incLanes="" intLanes="" shape="311.22,280.28 309.23,280.32"/>
    <junction id="31" type="priority" x="307.77" y="169.08" incLanes="103#0_0 -100#2_0 -100#2_1 100#1_0 100#1_1" intLanes=":31_0_0 :31_0_1 :31_2_0 :31_2_1" shape="306.94,177.00 308.94,176.96 309.09,176.12 309.29,175.82 309.58,175.61 309.95,175.48 310.41,175.42 310.12,162.63 309.29,162.48 308.99,162.28 308.78,161.99 308.64,161.62 308.59,161.16 306.59,161.20 306.44,162.04 306.24,162.34 305.95,162.55 305.58,162.69 305.13,162.74 305.41,175.53 306.25,175.68 306.54,175.88 306.76,176.17 306.89,176.54">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="32" type="dead_end" x="305.31" y="57.86" incLanes="103#1_0" intLanes="" shape="304.31,57.88 306.31,57.84"/>
    <junction id="4" type="priority" x="613.07" y="162.34" incLanes="100#3_0 100#3_1" intLanes=":4_0_0" shape="613.07,162.34 612.93,155.94 613.07,162.34">
        <request index="0" response="0" foes="0" cont="0"/>
    </junction>
    <junction id="40" type="dead_end" x="0.00" y="64.62" incLanes="" intLanes="" shape="0.04,66.22 -0.04,63.02"/>
    <junction id="41" type="dead_end" x="610.62" y="51.12" incLanes="104#1_0" intLanes="" shape="610.58,49.52 610.65,52.72"/>

    <junction id=":2_18_0" type="internal" x="209.58" y="172.14" incLanes=":2_7_0 100#0_0 100#0_1" intLanes=":2_1_0 :2_2_0 :2_10_0 :2_11_0 :2_12_0 :2_13_0 :2_14_0 :2_14_1"/>
    <junction id=":2_19_0" type="internal" x="212.02" y="172.00" incLanes=":2_8_0 -101#1_0 100#0_0 100#0_1 101#0_0" intLanes=":2_2_0 :2_9_0 :2_14_0 :2_14_1"/>
    <junction id=":2_20_0" type="internal" x="202.42" y="170.52" incLanes=":2_16_0 -100#1_0 -100#1_1" intLanes=":2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_5_1 :2_10_0 :2_11_0"/>
    <junction id=":2_21_0" type="internal" x="199.98" y="170.66" incLanes=":2_17_0 -100#1_0 -100#1_1 -101#1_0 101#0_0" intLanes=":2_0_0 :2_5_0 :2_5_1 :2_11_0"/>
    <junction id=":3_11_0" type="internal" x="412.89" y="167.66" incLanes=":3_5_0 100#2_0 100#2_1" intLanes=":3_1_0 :3_2_0 :3_7_0 :3_8_0 :3_8_1"/>
    <junction id=":3_12_0" type="internal" x="413.95" y="167.54" incLanes=":3_6_0 100#2_0 100#2_1 102#0_0" intLanes=":3_2_0 :3_8_0 :3_8_1"/>
    <junction id=":3_13_0" type="internal" x="405.12" y="166.13" incLanes=":3_10_0 -100#3_0 -100#3_1 102#0_0" intLanes=":3_0_0 :3_3_0 :3_3_1"/>

    <connection from="-100#0" to="100#0" fromLane="1" toLane="1" via=":1_0_0" dir="t" state="M"/>
    <connection from="-100#1" to="-101#0" fromLane="0" toLane="0" via=":2_4_0" dir="r" state="M"/>
    <connection from="-100#1" to="-100#0" fromLane="0" toLane="0" via=":2_5_0" dir="s" state="M"/>
    <connection from="-100#1" to="-100#0" fromLane="1" toLane="1" via=":2_5_1" dir="s" state="M"/>
    <connection from="-100#1" to="101#1" fromLane="1" toLane="0" via=":2_7_0" dir="l" state="m"/>
    <connection from="-100#1" to="100#1" fromLane="1" toLane="1" via=":2_8_0" dir="t" state="m"/>
    <connection from="-100#2" to="-100#1" fromLane="0" toLane="0" via=":31_0_0" dir="s" state="M"/>
    <connection from="-100#2" to="-100#1" fromLane="1" toLane="1" via=":31_0_1" dir="s" state="M"/>
    <connection from="-100#3" to="-100#2" fromLane="0" toLane="0" via=":3_3_0" tl="3" linkIndex="3" dir="s" state="O"/>
    <connection from="-100#3" to="-100#2" fromLane="1" toLane="1" via=":3_3_1" tl="3" linkIndex="4" dir="s" state="O"/>
    <connection from="-100#3" to="102#1" fromLane="1" toLane="0" via=":3_5_0" tl="3" linkIndex="5" dir="l" state="o"/>
    <connection from="-100#3" to="100#3" fromLane="1" toLane="1" via=":3_6_0" tl="3" linkIndex="6" dir="t" state="o"/>
    <connection from="-101#0" to="101#0" fromLane="0" toLane="0" via=":10_0_0" dir="t" state="M"/>
    <connection from="-101#1" to="100#1" fromLane="0" toLane="0" via=":2_9_0" dir="r" state="m"/>
    <connection from="-101#1" to="-101#0" fromLane="0" toLane="0" via=":2_10_0" dir="s" state="m"/>
    <connection from="-101#1" to="-100#0" fromLane="0" toLane="1" via=":2_11_0" dir="l" state="m"/>
    <connection from="-101#1" to="101#1" fromLane="0" toLane="0" via=":2_12_0" dir="t" state="m"/>
    <connection from="-101#2" to="-101#1" fromLane="0" toLane="0" via=":11_1_0" tl="11" linkIndex="1" dir="s" state="o"/>
    <connection from="100#0" to="101#1" fromLane="0" toLane="0" via=":2_13_0" dir="r" state="M"/>
    <connection from="100#0" to="100#1" fromLane="0" toLane="0" via=":2_14_0" dir="s" state="M"/>
    <connection from="100#0" to="100#1" fromLane="1" toLane="1" via=":2_14_1" dir="s" state="M"/>
    <connection from="100#0" to="-101#0" fromLane="1" toLane="0" via=":2_16_0" dir="l" state="m"/>
    <connection from="100#0" to="-100#0" fromLane="1" toLane="1" via=":2_17_0" dir="t" state="m"/>
    <connection from="100#1" to="100#2" fromLane="0" toLane="0" via=":31_2_0" dir="s" state="M"/>
    <connection from="100#1" to="100#2" fromLane="1" toLane="1" via=":31_2_1" dir="s" state="M"/>
    <connection from="100#2" to="102#1" fromLane="0" toLane="0" via=":3_7_0" tl="3" linkIndex="7" dir="r" state="O"/>
    <connection from="100#2" to="100#3" fromLane="0" toLane="0" via=":3_8_0" tl="3" linkIndex="8" dir="s" state="O"/>
    <connection from="100#2" to="100#3" fromLane="1" toLane="1" via=":3_8_1" tl="3" linkIndex="9" dir="s" state="O"/>
    <connection from="100#2" to="-100#2" fromLane="1" toLane="1" via=":3_10_0" tl="3" linkIndex="10" dir="t" state="o"/>
    <connection from="100#3" to="-100#3" fromLane="1" toLane="1" via=":4_0_0" dir="t" state="M"/>
    <connection from="101#0" to="-100#0" fromLane="0" toLane="0" via=":2_0_0" dir="r" state="m"/>
    <connection from="101#0" to="101#1" fromLane="0" toLane="0" via=":2_1_0" dir="s" state="m"/>
    <connection from="101#0" to="100#1" fromLane="0" toLane="1" via=":2_2_0" dir="l" state="m"/>
    <connection from="101#0" to="-101#0" fromLane="0" toLane="0" via=":2_3_0" dir="t" state="m"/>
    <connection from="101#1" to="101#2" fromLane="0" toLane="0" via=":11_0_0" tl="11" linkIndex="0" dir="s" state="o"/>
    <connection from="101#2" to="-101#2" fromLane="0" toLane="0" via=":12_0_0" dir="t" state="M"/>
    <connection from="102#0" to="-100#2" fromLane="0" toLane="0" via=":3_0_0" tl="3" linkIndex="0" dir="r" state="o"/>
    <connection from="102#0" to="102#1" fromLane="0" toLane="0" via=":3_1_0" tl="3" linkIndex="1" dir="s" state="o"/>
    <connection from="102#0" to="100#3" fromLane="0" toLane="1" via=":3_2_0" tl="3" linkIndex="2" dir="l" state="o"/>
    <connection from="104#0" to="104#1" fromLane="0" toLane="0" via=":11_2_0" tl="11" linkIndex="-1" dir="s" state="M"/>

    <connection from=":1_0" to="100#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":10_0" to="101#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":11_0" to="101#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_1" to="-101#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_2" to="104#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_0" to="-101#2" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_0" to="-100#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_1" to="101#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_2" to="100#1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_3" to="-101#0" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_4" to="-101#0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_5" to="-100#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_5" to="-100#0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_7" to="101#1" fromLane="0" toLane="0" via=":2_18_0" dir="l" state="m"/>
    <connection from=":2_18" to="101#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_8" to="100#1" fromLane="0" toLane="1" via=":2_19_0" dir="t" state="m"/>
    <connection from=":2_19" to="100#1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2_9" to="100#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_10" to="-101#0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_11" to="-100#0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_12" to="101#1" fromLane="0" toLane="0" dir="t" state="M"/>
    <connection from=":2_13" to="101#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":2_14" to="100#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_14" to="100#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":2_16" to="-101#0" fromLane="0" toLane="0" via=":2_20_0" dir="l" state="m"/>
    <connection from=":2_20" to="-101#0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":2_17" to="-100#0" fromLane="0" toLane="1" via=":2_21_0" dir="t" state="m"/>
    <connection from=":2_21" to="-100#0" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3_0" to="-100#2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_1" to="102#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_2" to="100#3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_3" to="-100#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_3" to="-100#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_5" to="102#1" fromLane="0" toLane="0" via=":3_11_0" dir="l" state="m"/>
    <connection from=":3_11" to="102#1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":3_6" to="100#3" fromLane="0" toLane="1" via=":3_12_0" dir="t" state="m"/>
    <connection from=":3_12" to="100#3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3_7" to="102#1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":3_8" to="100#3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_8" to="100#3" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":3_10" to="-100#2" fromLane="0" toLane="1" via=":3_13_0" dir="t" state="m"/>
    <connection from=":3_13" to="-100#2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":31_0" to="-100#1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_0" to="-100#1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":31_2" to="100#2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":31_2" to="100#2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":4_0" to="-100#3" fromLane="0" toLane="1" dir="t" state="M"/>

</net>
