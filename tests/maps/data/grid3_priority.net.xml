<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13 01:27:51 by Eclipse SUMO netgenerate Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netgenerateConfiguration.xsd">

    <grid_network>
        <grid value="true"/>
        <grid.number value="3"/>
        <grid.length value="100"/>
    </grid_network>

    <output>
        <output-file value="g3.net.xml"/>
    </output>

    <building_defaults>
        <default.lanenumber value="2"/>
        <default-junction-type value="priority"/>
    </building_defaults>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":A0_0" function="internal">
        <lane id=":A0_0_0" index="0" speed="8.96" length="18.06" shape="-4.80,6.40 -4.10,1.50 -2.00,-2.00 1.50,-4.10 6.40,-4.80"/>
        <lane id=":A0_0_1" index="1" speed="7.66" length="12.90" shape="-1.60,6.40 -1.10,2.90 0.40,0.40 2.90,-1.10 6.40,-1.60"/>
    </edge>
    <edge id=":A0_2" function="internal">
        <lane id=":A0_2_0" index="0" speed="3.90" length="2.58" shape="6.40,4.80 5.70,4.90 5.20,5.20 4.90,5.70 4.80,6.40"/>
        <lane id=":A0_2_1" index="1" speed="6.08" length="7.74" shape="6.40,1.60 4.30,1.90 2.80,2.80 1.90,4.30 1.60,6.40"/>
    </edge>
    <edge id=":A1_0" function="internal">
        <lane id=":A1_0_0" index="0" speed="13.89" length="20.80" shape="-4.80,110.40 -4.80,89.60"/>
        <lane id=":A1_0_1" index="1" speed="13.89" length="20.80" shape="-1.60,110.40 -1.60,89.60"/>
    </edge>
    <edge id=":A1_2" function="internal">
        <lane id=":A1_2_0" index="0" speed="9.26" length="5.01" shape="-1.60,110.40 -0.89,105.44"/>
    </edge>
    <edge id=":A1_8" function="internal">
        <lane id=":A1_8_0" index="0" speed="9.26" length="14.34" shape="-0.89,105.44 -0.85,105.15 1.40,101.40 5.15,99.15 10.40,98.40"/>
    </edge>
    <edge id=":A1_3" function="internal">
        <lane id=":A1_3_0" index="0" speed="6.51" length="9.03" shape="10.40,104.80 7.95,105.15 6.20,106.20 5.15,107.95 4.80,110.40"/>
    </edge>
    <edge id=":A1_4" function="internal">
        <lane id=":A1_4_0" index="0" speed="9.26" length="19.35" shape="10.40,101.60 5.15,100.85 1.40,98.60 -0.85,94.85 -1.60,89.60"/>
    </edge>
    <edge id=":A1_5" function="internal">
        <lane id=":A1_5_0" index="0" speed="6.51" length="9.03" shape="4.80,89.60 5.15,92.05 6.20,93.80 7.95,94.85 10.40,95.20"/>
    </edge>
    <edge id=":A1_6" function="internal">
        <lane id=":A1_6_0" index="0" speed="13.89" length="20.80" shape="4.80,89.60 4.80,110.40"/>
        <lane id=":A1_6_1" index="1" speed="13.89" length="20.80" shape="1.60,89.60 1.60,110.40"/>
    </edge>
    <edge id=":A2_0" function="internal">
        <lane id=":A2_0_0" index="0" speed="8.96" length="18.06" shape="6.40,204.80 1.50,204.10 -2.00,202.00 -4.10,198.50 -4.80,193.60"/>
        <lane id=":A2_0_1" index="1" speed="7.66" length="12.90" shape="6.40,201.60 2.90,201.10 0.40,199.60 -1.10,197.10 -1.60,193.60"/>
    </edge>
    <edge id=":A2_2" function="internal">
        <lane id=":A2_2_0" index="0" speed="3.90" length="2.58" shape="4.80,193.60 4.90,194.30 5.20,194.80 5.70,195.10 6.40,195.20"/>
        <lane id=":A2_2_1" index="1" speed="6.08" length="7.74" shape="1.60,193.60 1.90,195.70 2.80,197.20 4.30,198.10 6.40,198.40"/>
    </edge>
    <edge id=":B0_0" function="internal">
        <lane id=":B0_0_0" index="0" speed="6.51" length="9.03" shape="95.20,10.40 94.85,7.95 93.80,6.20 92.05,5.15 89.60,4.80"/>
    </edge>
    <edge id=":B0_1" function="internal">
        <lane id=":B0_1_0" index="0" speed="9.26" length="19.35" shape="98.40,10.40 99.15,5.15 101.40,1.40 105.15,-0.85 110.40,-1.60"/>
    </edge>
    <edge id=":B0_2" function="internal">
        <lane id=":B0_2_0" index="0" speed="6.51" length="9.03" shape="110.40,4.80 107.95,5.15 106.20,6.20 105.15,7.95 104.80,10.40"/>
    </edge>
    <edge id=":B0_3" function="internal">
        <lane id=":B0_3_0" index="0" speed="13.89" length="20.80" shape="110.40,4.80 89.60,4.80"/>
        <lane id=":B0_3_1" index="1" speed="13.89" length="20.80" shape="110.40,1.60 89.60,1.60"/>
    </edge>
    <edge id=":B0_5" function="internal">
        <lane id=":B0_5_0" index="0" speed="13.89" length="20.80" shape="89.60,-4.80 110.40,-4.80"/>
        <lane id=":B0_5_1" index="1" speed="13.89" length="20.80" shape="89.60,-1.60 110.40,-1.60"/>
    </edge>
    <edge id=":B0_7" function="internal">
        <lane id=":B0_7_0" index="0" speed="9.26" length="5.01" shape="89.60,-1.60 94.56,-0.89"/>
    </edge>
    <edge id=":B0_8" function="internal">
        <lane id=":B0_8_0" index="0" speed="9.26" length="14.34" shape="94.56,-0.89 94.85,-0.85 98.60,1.40 100.85,5.15 101.60,10.40"/>
    </edge>
    <edge id=":B1_0" function="internal">
        <lane id=":B1_0_0" index="0" speed="6.51" length="9.03" shape="95.20,110.40 94.85,107.95 93.80,106.20 92.05,105.15 89.60,104.80"/>
    </edge>
    <edge id=":B1_1" function="internal">
        <lane id=":B1_1_0" index="0" speed="13.89" length="20.80" shape="95.20,110.40 95.20,89.60"/>
        <lane id=":B1_1_1" index="1" speed="13.89" length="20.80" shape="98.40,110.40 98.40,89.60"/>
    </edge>
    <edge id=":B1_3" function="internal">
        <lane id=":B1_3_0" index="0" speed="9.26" length="5.01" shape="98.40,110.40 99.11,105.44"/>
    </edge>
    <edge id=":B1_16" function="internal">
        <lane id=":B1_16_0" index="0" speed="9.26" length="14.34" shape="99.11,105.44 99.15,105.15 101.40,101.40 105.15,99.15 110.40,98.40"/>
    </edge>
    <edge id=":B1_4" function="internal">
        <lane id=":B1_4_0" index="0" speed="6.51" length="9.03" shape="110.40,104.80 107.95,105.15 106.20,106.20 105.15,107.95 104.80,110.40"/>
    </edge>
    <edge id=":B1_5" function="internal">
        <lane id=":B1_5_0" index="0" speed="13.89" length="20.80" shape="110.40,104.80 89.60,104.80"/>
        <lane id=":B1_5_1" index="1" speed="13.89" length="20.80" shape="110.40,101.60 89.60,101.60"/>
    </edge>
    <edge id=":B1_7" function="internal">
        <lane id=":B1_7_0" index="0" speed="9.26" length="19.35" shape="110.40,101.60 105.15,100.85 101.40,98.60 99.15,94.85 98.40,89.60"/>
    </edge>
    <edge id=":B1_8" function="internal">
        <lane id=":B1_8_0" index="0" speed="6.51" length="9.03" shape="104.80,89.60 105.15,92.05 106.20,93.80 107.95,94.85 110.40,95.20"/>
    </edge>
    <edge id=":B1_9" function="internal">
        <lane id=":B1_9_0" index="0" speed="13.89" length="20.80" shape="104.80,89.60 104.80,110.40"/>
        <lane id=":B1_9_1" index="1" speed="13.89" length="20.80" shape="101.60,89.60 101.60,110.40"/>
    </edge>
    <edge id=":B1_11" function="internal">
        <lane id=":B1_11_0" index="0" speed="9.26" length="5.01" shape="101.60,89.60 100.89,94.56"/>
    </edge>
    <edge id=":B1_17" function="internal">
        <lane id=":B1_17_0" index="0" speed="9.26" length="14.34" shape="100.89,94.56 100.85,94.85 98.60,98.60 94.85,100.85 89.60,101.60"/>
    </edge>
    <edge id=":B1_12" function="internal">
        <lane id=":B1_12_0" index="0" speed="6.51" length="9.03" shape="89.60,95.20 92.05,94.85 93.80,93.80 94.85,92.05 95.20,89.60"/>
    </edge>
    <edge id=":B1_13" function="internal">
        <lane id=":B1_13_0" index="0" speed="13.89" length="20.80" shape="89.60,95.20 110.40,95.20"/>
        <lane id=":B1_13_1" index="1" speed="13.89" length="20.80" shape="89.60,98.40 110.40,98.40"/>
    </edge>
    <edge id=":B1_15" function="internal">
        <lane id=":B1_15_0" index="0" speed="9.26" length="19.35" shape="89.60,98.40 94.85,99.15 98.60,101.40 100.85,105.15 101.60,110.40"/>
    </edge>
    <edge id=":B2_0" function="internal">
        <lane id=":B2_0_0" index="0" speed="13.89" length="20.80" shape="110.40,204.80 89.60,204.80"/>
        <lane id=":B2_0_1" index="1" speed="13.89" length="20.80" shape="110.40,201.60 89.60,201.60"/>
    </edge>
    <edge id=":B2_2" function="internal">
        <lane id=":B2_2_0" index="0" speed="9.26" length="5.01" shape="110.40,201.60 105.44,200.89"/>
    </edge>
    <edge id=":B2_8" function="internal">
        <lane id=":B2_8_0" index="0" speed="9.26" length="14.34" shape="105.44,200.89 105.15,200.85 101.40,198.60 99.15,194.85 98.40,189.60"/>
    </edge>
    <edge id=":B2_3" function="internal">
        <lane id=":B2_3_0" index="0" speed="6.51" length="9.03" shape="104.80,189.60 105.15,192.05 106.20,193.80 107.95,194.85 110.40,195.20"/>
    </edge>
    <edge id=":B2_4" function="internal">
        <lane id=":B2_4_0" index="0" speed="9.26" length="19.35" shape="101.60,189.60 100.85,194.85 98.60,198.60 94.85,200.85 89.60,201.60"/>
    </edge>
    <edge id=":B2_5" function="internal">
        <lane id=":B2_5_0" index="0" speed="6.51" length="9.03" shape="89.60,195.20 92.05,194.85 93.80,193.80 94.85,192.05 95.20,189.60"/>
    </edge>
    <edge id=":B2_6" function="internal">
        <lane id=":B2_6_0" index="0" speed="13.89" length="20.80" shape="89.60,195.20 110.40,195.20"/>
        <lane id=":B2_6_1" index="1" speed="13.89" length="20.80" shape="89.60,198.40 110.40,198.40"/>
    </edge>
    <edge id=":C0_0" function="internal">
        <lane id=":C0_0_0" index="0" speed="3.90" length="2.58" shape="195.20,6.40 195.10,5.70 194.80,5.20 194.30,4.90 193.60,4.80"/>
        <lane id=":C0_0_1" index="1" speed="6.08" length="7.74" shape="198.40,6.40 198.10,4.30 197.20,2.80 195.70,1.90 193.60,1.60"/>
    </edge>
    <edge id=":C0_2" function="internal">
        <lane id=":C0_2_0" index="0" speed="8.96" length="18.06" shape="193.60,-4.80 198.50,-4.10 202.00,-2.00 204.10,1.50 204.80,6.40"/>
        <lane id=":C0_2_1" index="1" speed="7.66" length="12.90" shape="193.60,-1.60 197.10,-1.10 199.60,0.40 201.10,2.90 201.60,6.40"/>
    </edge>
    <edge id=":C1_0" function="internal">
        <lane id=":C1_0_0" index="0" speed="6.51" length="9.03" shape="195.20,110.40 194.85,107.95 193.80,106.20 192.05,105.15 189.60,104.80"/>
    </edge>
    <edge id=":C1_1" function="internal">
        <lane id=":C1_1_0" index="0" speed="13.89" length="20.80" shape="195.20,110.40 195.20,89.60"/>
        <lane id=":C1_1_1" index="1" speed="13.89" length="20.80" shape="198.40,110.40 198.40,89.60"/>
    </edge>
    <edge id=":C1_3" function="internal">
        <lane id=":C1_3_0" index="0" speed="13.89" length="20.80" shape="204.80,89.60 204.80,110.40"/>
        <lane id=":C1_3_1" index="1" speed="13.89" length="20.80" shape="201.60,89.60 201.60,110.40"/>
    </edge>
    <edge id=":C1_5" function="internal">
        <lane id=":C1_5_0" index="0" speed="9.26" length="5.01" shape="201.60,89.60 200.89,94.56"/>
    </edge>
    <edge id=":C1_8" function="internal">
        <lane id=":C1_8_0" index="0" speed="9.26" length="14.34" shape="200.89,94.56 200.85,94.85 198.60,98.60 194.85,100.85 189.60,101.60"/>
    </edge>
    <edge id=":C1_6" function="internal">
        <lane id=":C1_6_0" index="0" speed="6.51" length="9.03" shape="189.60,95.20 192.05,94.85 193.80,93.80 194.85,92.05 195.20,89.60"/>
    </edge>
    <edge id=":C1_7" function="internal">
        <lane id=":C1_7_0" index="0" speed="9.26" length="19.35" shape="189.60,98.40 194.85,99.15 198.60,101.40 200.85,105.15 201.60,110.40"/>
    </edge>
    <edge id=":C2_0" function="internal">
        <lane id=":C2_0_0" index="0" speed="8.96" length="18.06" shape="204.80,193.60 204.10,198.50 202.00,202.00 198.50,204.10 193.60,204.80"/>
        <lane id=":C2_0_1" index="1" speed="7.66" length="12.90" shape="201.60,193.60 201.10,197.10 199.60,199.60 197.10,201.10 193.60,201.60"/>
    </edge>
    <edge id=":C2_2" function="internal">
        <lane id=":C2_2_0" index="0" speed="3.90" length="2.58" shape="193.60,195.20 194.30,195.10 194.80,194.80 195.10,194.30 195.20,193.60"/>
        <lane id=":C2_2_1" index="1" speed="6.08" length="7.74" shape="193.60,198.40 195.70,198.10 197.20,197.20 198.10,195.70 198.40,193.60"/>
    </edge>

    <edge id="A0A1" from="A0" to="A1" priority="-1">
        <lane id="A0A1_0" index="0" speed="13.89" length="83.20" shape="4.80,6.40 4.80,89.60"/>
        <lane id="A0A1_1" index="1" speed="13.89" length="83.20" shape="1.60,6.40 1.60,89.60"/>
    </edge>
    <edge id="A0B0" from="A0" to="B0" priority="-1">
        <lane id="A0B0_0" index="0" speed="13.89" length="83.20" shape="6.40,-4.80 89.60,-4.80"/>
        <lane id="A0B0_1" index="1" speed="13.89" length="83.20" shape="6.40,-1.60 89.60,-1.60"/>
    </edge>
    <edge id="A1A0" from="A1" to="A0" priority="-1">
        <lane id="A1A0_0" index="0" speed="13.89" length="83.20" shape="-4.80,89.60 -4.80,6.40"/>
        <lane id="A1A0_1" index="1" speed="13.89" length="83.20" shape="-1.60,89.60 -1.60,6.40"/>
    </edge>
    <edge id="A1A2" from="A1" to="A2" priority="-1">
        <lane id="A1A2_0" index="0" speed="13.89" length="83.20" shape="4.80,110.40 4.80,193.60"/>
        <lane id="A1A2_1" index="1" speed="13.89" length="83.20" shape="1.60,110.40 1.60,193.60"/>
    </edge>
    <edge id="A1B1" from="A1" to="B1" priority="-1">
        <lane id="A1B1_0" index="0" speed="13.89" length="79.20" shape="10.40,95.20 89.60,95.20"/>
        <lane id="A1B1_1" index="1" speed="13.89" length="79.20" shape="10.40,98.40 89.60,98.40"/>
    </edge>
    <edge id="A2A1" from="A2" to="A1" priority="-1">
        <lane id="A2A1_0" index="0" speed="13.89" length="83.20" shape="-4.80,193.60 -4.80,110.40"/>
        <lane id="A2A1_1" index="1" speed="13.89" length="83.20" shape="-1.60,193.60 -1.60,110.40"/>
    </edge>
    <edge id="A2B2" from="A2" to="B2" priority="-1">
        <lane id="A2B2_0" index="0" speed="13.89" length="83.20" shape="6.40,195.20 89.60,195.20"/>
        <lane id="A2B2_1" index="1" speed="13.89" length="83.20" shape="6.40,198.40 89.60,198.40"/>
    </edge>
    <edge id="B0A0" from="B0" to="A0" priority="-1">
        <lane id="B0A0_0" index="0" speed="13.89" length="83.20" shape="89.60,4.80 6.40,4.80"/>
        <lane id="B0A0_1" index="1" speed="13.89" length="83.20" shape="89.60,1.60 6.40,1.60"/>
    </edge>
    <edge id="B0B1" from="B0" to="B1" priority="-1">
        <lane id="B0B1_0" index="0" speed="13.89" length="79.20" shape="104.80,10.40 104.80,89.60"/>
        <lane id="B0B1_1" index="1" speed="13.89" length="79.20" shape="101.60,10.40 101.60,89.60"/>
    </edge>
    <edge id="B0C0" from="B0" to="C0" priority="-1">
        <lane id="B0C0_0" index="0" speed="13.89" length="83.20" shape="110.40,-4.80 193.60,-4.80"/>
        <lane id="B0C0_1" index="1" speed="13.89" length="83.20" shape="110.40,-1.60 193.60,-1.60"/>
    </edge>
    <edge id="B1A1" from="B1" to="A1" priority="-1">
        <lane id="B1A1_0" index="0" speed="13.89" length="79.20" shape="89.60,104.80 10.40,104.80"/>
        <lane id="B1A1_1" index="1" speed="13.89" length="79.20" shape="89.60,101.60 10.40,101.60"/>
    </edge>
    <edge id="B1B0" from="B1" to="B0" priority="-1">
        <lane id="B1B0_0" index="0" speed="13.89" length="79.20" shape="95.20,89.60 95.20,10.40"/>
        <lane id="B1B0_1" index="1" speed="13.89" length="79.20" shape="98.40,89.60 98.40,10.40"/>
    </edge>
    <edge id="B1B2" from="B1" to="B2" priority="-1">
        <lane id="B1B2_0" index="0" speed="13.89" length="79.20" shape="104.80,110.40 104.80,189.60"/>
        <lane id="B1B2_1" index="1" speed="13.89" length="79.20" shape="101.60,110.40 101.60,189.60"/>
    </edge>
    <edge id="B1C1" from="B1" to="C1" priority="-1">
        <lane id="B1C1_0" index="0" speed="13.89" length="79.20" shape="110.40,95.20 189.60,95.20"/>
        <lane id="B1C1_1" index="1" speed="13.89" length="79.20" shape="110.40,98.40 189.60,98.40"/>
    </edge>
    <edge id="B2A2" from="B2" to="A2" priority="-1">
        <lane id="B2A2_0" index="0" speed="13.89" length="83.20" shape="89.60,204.80 6.40,204.80"/>
        <lane id="B2A2_1" index="1" speed="13.89" length="83.20" shape="89.60,201.60 6.40,201.60"/>
    </edge>
    <edge id="B2B1" from="B2" to="B1" priority="-1">
        <lane id="B2B1_0" index="0" speed="13.89" length="79.20" shape="95.20,189.60 95.20,110.40"/>
        <lane id="B2B1_1" index="1" speed="13.89" length="79.20" shape="98.40,189.60 98.40,110.40"/>
    </edge>
    <edge id="B2C2" from="B2" to="C2" priority="-1">
        <lane id="B2C2_0" index="0" speed="13.89" length="83.20" shape="110.40,195.20 193.60,195.20"/>
        <lane id="B2C2_1" index="1" speed="13.89" length="83.20" shape="110.40,198.40 193.60,198.40"/>
    </edge>
    <edge id="C0B0" from="C0" to="B0" priority="-1">
        <lane id="C0B0_0" index="0" speed="13.89" length="83.20" shape="193.60,4.80 110.40,4.80"/>
        <lane id="C0B0_1" index="1" speed="13.89" length="83.20" shape="193.60,1.60 110.40,1.60"/>
    </edge>
    <edge id="C0C1" from="C0" to="C1" priority="-1">
        <lane id="C0C1_0" index="0" speed="13.89" length="83.20" shape="204.80,6.40 204.80,89.60"/>
        <lane id="C0C1_1" index="1" speed="13.89" length="83.20" shape="201.60,6.40 201.60,89.60"/>
    </edge>
    <edge id="C1B1" from="C1" to="B1" priority="-1">
        <lane id="C1B1_0" index="0" speed="13.89" length="79.20" shape="189.60,104.80 110.40,104.80"/>
        <lane id="C1B1_1" index="1" speed="13.89" length="79.20" shape="189.60,101.60 110.40,101.60"/>
    </edge>
    <edge id="C1C0" from="C1" to="C0" priority="-1">
        <lane id="C1C0_0" index="0" speed="13.89" length="83.20" shape="195.20,89.60 195.20,6.40"/>
        <lane id="C1C0_1" index="1" speed="13.89" length="83.20" shape="198.40,89.60 198.40,6.40"/>
    </edge>
    <edge id="C1C2" from="C1" to="C2" priority="-1">
        <lane id="C1C2_0" index="0" speed="13.89" length="83.20" shape="204.80,110.40 204.80,193.60"/>
        <lane id="C1C2_1" index="1" speed="13.89" length="83.20" shape="201.60,110.40 201.60,193.60"/>
    </edge>
    <edge id="C2B2" from="C2" to="B2" priority="-1">
        <lane id="C2B2_0" index="0" speed="13.89" length="83.20" shape="193.60,204.80 110.40,204.80"/>
        <lane id="C2B2_1" index="1" speed="13.89" length="83.20" shape="193.60,201.60 110.40,201.60"/>
    </edge>
    <edge id="C2C1" from="C2" to="C1" priority="-1">
        <lane id="C2C1_0" index="0" speed="13.89" length="83.20" shape="195.20,193.60 195.20,110.40"/>
        <lane id="C2C1_1" index="1" speed="13.89" length="83.20" shape="198.40,193.60 198.40,110.40"/>
    </edge>

    <junction id="A0" type="priority" x="0.00" y="0.00" incLanes="A1A0_0 A1A0_1 B0A0_0 B0A0_1" intLanes=":A0_0_0 :A0_0_1 :A0_2_0 :A0_2_1" shape="-6.40,6.40 6.40,6.40 6.40,-6.40 2.49,-6.04 -0.71,-4.98 -3.20,-3.20 -4.98,-0.71 -6.04,2.49">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="A1" type="priority" x="0.00" y="100.00" incLanes="A2A1_0 A2A1_1 B1A1_0 B1A1_1 A0A1_0 A0A1_1" intLanes=":A1_0_0 :A1_0_1 :A1_8_0 :A1_3_0 :A1_4_0 :A1_5_0 :A1_6_0 :A1_6_1" shape="-6.40,110.40 6.40,110.40 6.84,108.18 7.40,107.40 8.18,106.84 9.18,106.51 10.40,106.40 10.40,93.60 8.18,93.16 7.40,92.60 6.84,91.82 6.51,90.82 6.40,89.60 -6.40,89.60">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="A2" type="priority" x="0.00" y="200.00" incLanes="B2A2_0 B2A2_1 A1A2_0 A1A2_1" intLanes=":A2_0_0 :A2_0_1 :A2_2_0 :A2_2_1" shape="6.40,206.40 6.40,193.60 -6.40,193.60 -6.04,197.51 -4.98,200.71 -3.20,203.20 -0.71,204.98 2.49,206.04">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="B0" type="priority" x="100.00" y="0.00" incLanes="B1B0_0 B1B0_1 C0B0_0 C0B0_1 A0B0_0 A0B0_1" intLanes=":B0_0_0 :B0_1_0 :B0_2_0 :B0_3_0 :B0_3_1 :B0_5_0 :B0_5_1 :B0_8_0" shape="93.60,10.40 106.40,10.40 106.84,8.18 107.40,7.40 108.18,6.84 109.18,6.51 110.40,6.40 110.40,-6.40 89.60,-6.40 89.60,6.40 91.82,6.84 92.60,7.40 93.16,8.18 93.49,9.18">
        <request index="0" response="00011000" foes="00011000" cont="0"/>
        <request index="1" response="11111000" foes="11111000" cont="0"/>
        <request index="2" response="00000000" foes="00000000" cont="0"/>
        <request index="3" response="00000000" foes="10000011" cont="0"/>
        <request index="4" response="00000000" foes="10000011" cont="0"/>
        <request index="5" response="00000000" foes="00000010" cont="0"/>
        <request index="6" response="00000000" foes="00000010" cont="0"/>
        <request index="7" response="00011000" foes="00011010" cont="1"/>
    </junction>
    <junction id="B1" type="priority" x="100.00" y="100.00" incLanes="B2B1_0 B2B1_1 C1B1_0 C1B1_1 B0B1_0 B0B1_1 A1B1_0 A1B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_16_0 :B1_4_0 :B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_17_0 :B1_12_0 :B1_13_0 :B1_13_1 :B1_15_0" shape="93.60,110.40 106.40,110.40 106.84,108.18 107.40,107.40 108.18,106.84 109.18,106.51 110.40,106.40 110.40,93.60 108.18,93.16 107.40,92.60 106.84,91.82 106.51,90.82 106.40,89.60 93.60,89.60 93.16,91.82 92.60,92.60 91.82,93.16 90.82,93.49 89.60,93.60 89.60,106.40 91.82,106.84 92.60,107.40 93.16,108.18 93.49,109.18">
        <request index="0"  response="0000000000000000" foes="0000000001100000" cont="0"/>
        <request index="1"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="2"  response="0000000000000000" foes="1111100011100000" cont="0"/>
        <request index="3"  response="0000011000000000" foes="1110011011100000" cont="1"/>
        <request index="4"  response="0000011000000000" foes="0000011000000000" cont="0"/>
        <request index="5"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="6"  response="0000111000001111" foes="1000111000001111" cont="0"/>
        <request index="7"  response="0110111000001110" foes="0110111000001110" cont="0"/>
        <request index="8"  response="0000000000000000" foes="0110000000000000" cont="0"/>
        <request index="9"  response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="10" response="0000000000000000" foes="1110000011111000" cont="0"/>
        <request index="11" response="0000000000000110" foes="1110000011100110" cont="1"/>
        <request index="12" response="0000000000000110" foes="0000000000000110" cont="0"/>
        <request index="13" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="14" response="0000111100001110" foes="0000111110001110" cont="0"/>
        <request index="15" response="0000111001101110" foes="0000111001101110" cont="0"/>
    </junction>
    <junction id="B2" type="priority" x="100.00" y="200.00" incLanes="C2B2_0 C2B2_1 B1B2_0 B1B2_1 A2B2_0 A2B2_1" intLanes=":B2_0_0 :B2_0_1 :B2_8_0 :B2_3_0 :B2_4_0 :B2_5_0 :B2_6_0 :B2_6_1" shape="110.40,206.40 110.40,193.60 108.18,193.16 107.40,192.60 106.84,191.82 106.51,190.82 106.40,189.60 93.60,189.60 93.16,191.82 92.60,192.60 91.82,193.16 90.82,193.49 89.60,193.60 89.60,206.40">
        <request index="0" response="00000000" foes="00010000" cont="0"/>
        <request index="1" response="00000000" foes="00010000" cont="0"/>
        <request index="2" response="11000000" foes="11010000" cont="1"/>
        <request index="3" response="11000000" foes="11000000" cont="0"/>
        <request index="4" response="11000111" foes="11000111" cont="0"/>
        <request index="5" response="00000000" foes="00000000" cont="0"/>
        <request index="6" response="00000000" foes="00011100" cont="0"/>
        <request index="7" response="00000000" foes="00011100" cont="0"/>
    </junction>
    <junction id="C0" type="priority" x="200.00" y="0.00" incLanes="C1C0_0 C1C0_1 B0C0_0 B0C0_1" intLanes=":C0_0_0 :C0_0_1 :C0_2_0 :C0_2_1" shape="193.60,6.40 206.40,6.40 206.04,2.49 204.98,-0.71 203.20,-3.20 200.71,-4.98 197.51,-6.04 193.60,-6.40">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>
    <junction id="C1" type="priority" x="200.00" y="100.00" incLanes="C2C1_0 C2C1_1 C0C1_0 C0C1_1 B1C1_0 B1C1_1" intLanes=":C1_0_0 :C1_1_0 :C1_1_1 :C1_3_0 :C1_3_1 :C1_8_0 :C1_6_0 :C1_7_0" shape="193.60,110.40 206.40,110.40 206.40,89.60 193.60,89.60 193.16,91.82 192.60,92.60 191.82,93.16 190.82,93.49 189.60,93.60 189.60,106.40 191.82,106.84 192.60,107.40 193.16,108.18 193.49,109.18">
        <request index="0" response="00000000" foes="00000000" cont="0"/>
        <request index="1" response="00000000" foes="11100000" cont="0"/>
        <request index="2" response="00000000" foes="11100000" cont="0"/>
        <request index="3" response="00000000" foes="10000000" cont="0"/>
        <request index="4" response="00000000" foes="10000000" cont="0"/>
        <request index="5" response="00000110" foes="10000110" cont="1"/>
        <request index="6" response="00000110" foes="00000110" cont="0"/>
        <request index="7" response="00111110" foes="00111110" cont="0"/>
    </junction>
    <junction id="C2" type="priority" x="200.00" y="200.00" incLanes="C1C2_0 C1C2_1 B2C2_0 B2C2_1" intLanes=":C2_0_0 :C2_0_1 :C2_2_0 :C2_2_1" shape="206.40,193.60 193.60,193.60 193.60,206.40 197.51,206.04 200.71,204.98 203.20,203.20 204.98,200.71 206.04,197.51">
        <request index="0" response="0000" foes="0000" cont="0"/>
        <request index="1" response="0000" foes="0000" cont="0"/>
        <request index="2" response="0000" foes="0000" cont="0"/>
        <request index="3" response="0000" foes="0000" cont="0"/>
    </junction>

    <junction id=":A1_8_0" type="internal" x="-0.89" y="105.44" incLanes=":A1_2_0 A0A1_0 A0A1_1" intLanes=":A1_4_0 :A1_6_0 :A1_6_1"/>
    <junction id=":B0_8_0" type="internal" x="94.56" y="-0.89" incLanes=":B0_7_0 C0B0_0 C0B0_1" intLanes=":B0_1_0 :B0_3_0 :B0_3_1"/>
    <junction id=":B1_16_0" type="internal" x="99.11" y="105.44" incLanes=":B1_3_0 B0B1_0 B0B1_1" intLanes=":B1_5_0 :B1_5_1 :B1_7_0 :B1_8_0 :B1_9_0 :B1_9_1 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B1_17_0" type="internal" x="100.89" y="94.56" incLanes=":B1_11_0 B2B1_0 B2B1_1" intLanes=":B1_0_0 :B1_1_0 :B1_1_1 :B1_5_0 :B1_5_1 :B1_7_0 :B1_13_0 :B1_13_1 :B1_15_0"/>
    <junction id=":B2_8_0" type="internal" x="105.44" y="200.89" incLanes=":B2_2_0 A2B2_0 A2B2_1" intLanes=":B2_4_0 :B2_6_0 :B2_6_1"/>
    <junction id=":C1_8_0" type="internal" x="200.89" y="94.56" incLanes=":C1_5_0 C2C1_0 C2C1_1" intLanes=":C1_1_0 :C1_1_1 :C1_7_0"/>

    <connection from="A0A1" to="A1B1" fromLane="0" toLane="0" via=":A1_5_0" dir="r" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="0" toLane="0" via=":A1_6_0" dir="s" state="M"/>
    <connection from="A0A1" to="A1A2" fromLane="1" toLane="1" via=":A1_6_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="0" toLane="0" via=":B0_5_0" dir="s" state="M"/>
    <connection from="A0B0" to="B0C0" fromLane="1" toLane="1" via=":B0_5_1" dir="s" state="M"/>
    <connection from="A0B0" to="B0B1" fromLane="1" toLane="1" via=":B0_7_0" dir="l" state="m"/>
    <connection from="A1A0" to="A0B0" fromLane="0" toLane="0" via=":A0_0_0" dir="l" state="M"/>
    <connection from="A1A0" to="A0B0" fromLane="1" toLane="1" via=":A0_0_1" dir="l" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="0" toLane="0" via=":A2_2_0" dir="r" state="M"/>
    <connection from="A1A2" to="A2B2" fromLane="1" toLane="1" via=":A2_2_1" dir="r" state="M"/>
    <connection from="A1B1" to="B1B0" fromLane="0" toLane="0" via=":B1_12_0" dir="r" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="0" toLane="0" via=":B1_13_0" dir="s" state="m"/>
    <connection from="A1B1" to="B1C1" fromLane="1" toLane="1" via=":B1_13_1" dir="s" state="m"/>
    <connection from="A1B1" to="B1B2" fromLane="1" toLane="1" via=":B1_15_0" dir="l" state="m"/>
    <connection from="A2A1" to="A1A0" fromLane="0" toLane="0" via=":A1_0_0" dir="s" state="M"/>
    <connection from="A2A1" to="A1A0" fromLane="1" toLane="1" via=":A1_0_1" dir="s" state="M"/>
    <connection from="A2A1" to="A1B1" fromLane="1" toLane="1" via=":A1_2_0" dir="l" state="m"/>
    <connection from="A2B2" to="B2B1" fromLane="0" toLane="0" via=":B2_5_0" dir="r" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="0" toLane="0" via=":B2_6_0" dir="s" state="M"/>
    <connection from="A2B2" to="B2C2" fromLane="1" toLane="1" via=":B2_6_1" dir="s" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="0" toLane="0" via=":A0_2_0" dir="r" state="M"/>
    <connection from="B0A0" to="A0A1" fromLane="1" toLane="1" via=":A0_2_1" dir="r" state="M"/>
    <connection from="B0B1" to="B1C1" fromLane="0" toLane="0" via=":B1_8_0" dir="r" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="0" toLane="0" via=":B1_9_0" dir="s" state="M"/>
    <connection from="B0B1" to="B1B2" fromLane="1" toLane="1" via=":B1_9_1" dir="s" state="M"/>
    <connection from="B0B1" to="B1A1" fromLane="1" toLane="1" via=":B1_11_0" dir="l" state="m"/>
    <connection from="B0C0" to="C0C1" fromLane="0" toLane="0" via=":C0_2_0" dir="l" state="M"/>
    <connection from="B0C0" to="C0C1" fromLane="1" toLane="1" via=":C0_2_1" dir="l" state="M"/>
    <connection from="B1A1" to="A1A2" fromLane="0" toLane="0" via=":A1_3_0" dir="r" state="m"/>
    <connection from="B1A1" to="A1A0" fromLane="1" toLane="1" via=":A1_4_0" dir="l" state="m"/>
    <connection from="B1B0" to="B0A0" fromLane="0" toLane="0" via=":B0_0_0" dir="r" state="m"/>
    <connection from="B1B0" to="B0C0" fromLane="1" toLane="1" via=":B0_1_0" dir="l" state="m"/>
    <connection from="B1B2" to="B2C2" fromLane="0" toLane="0" via=":B2_3_0" dir="r" state="m"/>
    <connection from="B1B2" to="B2A2" fromLane="1" toLane="1" via=":B2_4_0" dir="l" state="m"/>
    <connection from="B1C1" to="C1C0" fromLane="0" toLane="0" via=":C1_6_0" dir="r" state="m"/>
    <connection from="B1C1" to="C1C2" fromLane="1" toLane="1" via=":C1_7_0" dir="l" state="m"/>
    <connection from="B2A2" to="A2A1" fromLane="0" toLane="0" via=":A2_0_0" dir="l" state="M"/>
    <connection from="B2A2" to="A2A1" fromLane="1" toLane="1" via=":A2_0_1" dir="l" state="M"/>
    <connection from="B2B1" to="B1A1" fromLane="0" toLane="0" via=":B1_0_0" dir="r" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="0" toLane="0" via=":B1_1_0" dir="s" state="M"/>
    <connection from="B2B1" to="B1B0" fromLane="1" toLane="1" via=":B1_1_1" dir="s" state="M"/>
    <connection from="B2B1" to="B1C1" fromLane="1" toLane="1" via=":B1_3_0" dir="l" state="m"/>
    <connection from="B2C2" to="C2C1" fromLane="0" toLane="0" via=":C2_2_0" dir="r" state="M"/>
    <connection from="B2C2" to="C2C1" fromLane="1" toLane="1" via=":C2_2_1" dir="r" state="M"/>
    <connection from="C0B0" to="B0B1" fromLane="0" toLane="0" via=":B0_2_0" dir="r" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="0" toLane="0" via=":B0_3_0" dir="s" state="M"/>
    <connection from="C0B0" to="B0A0" fromLane="1" toLane="1" via=":B0_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="0" toLane="0" via=":C1_3_0" dir="s" state="M"/>
    <connection from="C0C1" to="C1C2" fromLane="1" toLane="1" via=":C1_3_1" dir="s" state="M"/>
    <connection from="C0C1" to="C1B1" fromLane="1" toLane="1" via=":C1_5_0" dir="l" state="m"/>
    <connection from="C1B1" to="B1B2" fromLane="0" toLane="0" via=":B1_4_0" dir="r" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="0" toLane="0" via=":B1_5_0" dir="s" state="m"/>
    <connection from="C1B1" to="B1A1" fromLane="1" toLane="1" via=":B1_5_1" dir="s" state="m"/>
    <connection from="C1B1" to="B1B0" fromLane="1" toLane="1" via=":B1_7_0" dir="l" state="m"/>
    <connection from="C1C0" to="C0B0" fromLane="0" toLane="0" via=":C0_0_0" dir="r" state="M"/>
    <connection from="C1C0" to="C0B0" fromLane="1" toLane="1" via=":C0_0_1" dir="r" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="0" toLane="0" via=":C2_0_0" dir="l" state="M"/>
    <connection from="C1C2" to="C2B2" fromLane="1" toLane="1" via=":C2_0_1" dir="l" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="0" toLane="0" via=":B2_0_0" dir="s" state="M"/>
    <connection from="C2B2" to="B2A2" fromLane="1" toLane="1" via=":B2_0_1" dir="s" state="M"/>
    <connection from="C2B2" to="B2B1" fromLane="1" toLane="1" via=":B2_2_0" dir="l" state="m"/>
    <connection from="C2C1" to="C1B1" fromLane="0" toLane="0" via=":C1_0_0" dir="r" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="0" toLane="0" via=":C1_1_0" dir="s" state="M"/>
    <connection from="C2C1" to="C1C0" fromLane="1" toLane="1" via=":C1_1_1" dir="s" state="M"/>

    <connection from=":A0_0" to="A0B0" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A0_0" to="A0B0" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A0_2" to="A0A1" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_0" to="A1A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A1_2" to="A1B1" fromLane="0" toLane="1" via=":A1_8_0" dir="l" state="m"/>
    <connection from=":A1_8" to="A1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_3" to="A1A2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_4" to="A1A0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":A1_5" to="A1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":A1_6" to="A1A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":A2_0" to="A2A1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":A2_2" to="A2B2" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":B0_0" to="B0A0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_1" to="B0C0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B0_2" to="B0B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_3" to="B0A0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B0_5" to="B0C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B0_7" to="B0B1" fromLane="0" toLane="1" via=":B0_8_0" dir="l" state="m"/>
    <connection from=":B0_8" to="B0B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_0" to="B1A1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_1" to="B1B0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_3" to="B1C1" fromLane="0" toLane="1" via=":B1_16_0" dir="l" state="m"/>
    <connection from=":B1_16" to="B1C1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_4" to="B1B2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_5" to="B1A1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_7" to="B1B0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_8" to="B1C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_9" to="B1B2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_11" to="B1A1" fromLane="0" toLane="1" via=":B1_17_0" dir="l" state="m"/>
    <connection from=":B1_17" to="B1A1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B1_12" to="B1B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B1_13" to="B1C1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B1_15" to="B1B2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_0" to="B2A2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":B2_2" to="B2B1" fromLane="0" toLane="1" via=":B2_8_0" dir="l" state="m"/>
    <connection from=":B2_8" to="B2B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_3" to="B2C2" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_4" to="B2A2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":B2_5" to="B2B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":B2_6" to="B2C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C0_0" to="C0B0" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C0_2" to="C0C1" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C1_0" to="C1B1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_1" to="C1C0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":C1_3" to="C1C2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":C1_5" to="C1B1" fromLane="0" toLane="1" via=":C1_8_0" dir="l" state="m"/>
    <connection from=":C1_8" to="C1B1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C1_6" to="C1C0" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C1_7" to="C1C2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="0" toLane="0" dir="l" state="M"/>
    <connection from=":C2_0" to="C2B2" fromLane="1" toLane="1" dir="l" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":C2_2" to="C2C1" fromLane="1" toLane="1" dir="r" state="M"/>

</net>
