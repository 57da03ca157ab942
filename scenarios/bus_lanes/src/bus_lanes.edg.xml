<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- avenue: lane 0 allow="bus" (bus lane), lanes 1-2 general traffic -->
    <edge id="W_B1" from="W" to="B1" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B1_B2" from="B1" to="B2" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B2_B3" from="B2" to="B3" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B3_E" from="B3" to="E" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="E_B3" from="E" to="B3" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B3_B2" from="B3" to="B2" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B2_B1" from="B2" to="B1" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <edge id="B1_W" from="B1" to="W" type="avenue">
        <lane index="0" allow="bus"/>
    </edge>
    <!-- cross streets -->
    <edge id="N1_B1" from="N1" to="B1" type="minor"/>
    <edge id="B1_N1" from="B1" to="N1" type="minor"/>
    <edge id="S1_B1" from="S1" to="B1" type="minor"/>
    <edge id="B1_S1" from="B1" to="S1" type="minor"/>
    <edge id="N2_B2" from="N2" to="B2" type="minor"/>
    <edge id="B2_N2" from="B2" to="N2" type="minor"/>
    <edge id="S2_B2" from="S2" to="B2" type="minor"/>
    <edge id="B2_S2" from="B2" to="S2" type="minor"/>
    <edge id="N3_B3" from="N3" to="B3" type="minor"/>
    <edge id="B3_N3" from="B3" to="N3" type="minor"/>
    <edge id="S3_B3" from="S3" to="B3" type="minor"/>
    <edge id="B3_S3" from="B3" to="S3" type="minor"/>
</edges>
