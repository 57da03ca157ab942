<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- eastbound; *_J? edges with 3 lanes are the turn-pocket approaches -->
    <edge id="W_K0" from="W" to="K0" type="arterial"/>
    <edge id="K0_J1" from="K0" to="J1" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J1_L1" from="J1" to="L1" type="arterial"/>
    <edge id="L1_K1" from="L1" to="K1" type="arterial"/>
    <edge id="K1_J2" from="K1" to="J2" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J2_L2" from="J2" to="L2" type="arterial"/>
    <edge id="L2_K2" from="L2" to="K2" type="arterial"/>
    <edge id="K2_J3" from="K2" to="J3" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J3_L3" from="J3" to="L3" type="arterial"/>
    <edge id="L3_E" from="L3" to="E" type="arterial"/>
    <!-- westbound -->
    <edge id="E_L3" from="E" to="L3" type="arterial"/>
    <edge id="L3_J3" from="L3" to="J3" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J3_K2" from="J3" to="K2" type="arterial"/>
    <edge id="K2_L2" from="K2" to="L2" type="arterial"/>
    <edge id="L2_J2" from="L2" to="J2" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J2_K1" from="J2" to="K1" type="arterial"/>
    <edge id="K1_L1" from="K1" to="L1" type="arterial"/>
    <edge id="L1_J1" from="L1" to="J1" type="arterial" numLanes="3">
        <lane index="1" changeLeft="emergency authority"/>
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="J1_K0" from="J1" to="K0" type="arterial"/>
    <edge id="K0_W" from="K0" to="W" type="arterial"/>
    <!-- cross streets -->
    <edge id="N1_J1" from="N1" to="J1" type="minor"/>
    <edge id="J1_N1" from="J1" to="N1" type="minor"/>
    <edge id="S1_J1" from="S1" to="J1" type="minor"/>
    <edge id="J1_S1" from="J1" to="S1" type="minor"/>
    <edge id="N2_J2" from="N2" to="J2" type="collector"/>
    <edge id="J2_N2" from="J2" to="N2" type="collector"/>
    <edge id="S2_J2" from="S2" to="J2" type="collector"/>
    <edge id="J2_S2" from="J2" to="S2" type="collector"/>
    <edge id="N3_J3" from="N3" to="J3" type="minor"/>
    <edge id="J3_N3" from="J3" to="N3" type="minor"/>
    <edge id="S3_J3" from="S3" to="J3" type="minor"/>
    <edge id="J3_S3" from="J3" to="S3" type="minor"/>
</edges>
