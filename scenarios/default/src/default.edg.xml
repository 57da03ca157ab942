<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- arterial, row 2: 3 lanes per direction -->
    <edge id="WA2_A2" from="WA2" to="A2" type="arterial"/>
    <edge id="A2_pA2B2" from="A2" to="pA2B2" type="arterial"/>
    <edge id="C2_EC2" from="C2" to="EC2" type="arterial"/>
    <edge id="EC2_C2" from="EC2" to="C2" type="arterial"/>
    <edge id="C2_pC2B2" from="C2" to="pC2B2" type="arterial"/>
    <edge id="B2_A2" from="B2" to="A2" type="arterial"/>
    <edge id="A2_WA2" from="A2" to="WA2" type="arterial"/>
    <edge id="B2_C2" from="B2" to="C2" type="arterial"/>
    <!-- 50 m approach zones into B2 (lane-change bans):
         eastbound: the left-turn lane 2 may not be left (changeRight banned, one-way solid line);
         westbound: no changes between lanes 0 and 1 at all (solid line), lane 1 to 2 free -->
    <edge id="pA2B2_B2" from="pA2B2" to="B2" type="arterial">
        <lane index="2" changeRight="emergency authority"/>
    </edge>
    <edge id="pC2B2_B2" from="pC2B2" to="B2" type="arterial">
        <lane index="0" changeLeft="emergency authority"/>
        <lane index="1" changeRight="emergency authority"/>
    </edge>
    <!-- collectors, columns A B C: 2 lanes per direction -->
    <edge id="SA1_A1" from="SA1" to="A1" type="collector"/>
    <edge id="A1_SA1" from="A1" to="SA1" type="collector"/>
    <edge id="A1_A2" from="A1" to="A2" type="collector"/>
    <edge id="A2_A1" from="A2" to="A1" type="collector"/>
    <edge id="A2_A3" from="A2" to="A3" type="collector"/>
    <edge id="A3_A2" from="A3" to="A2" type="collector"/>
    <edge id="A3_NA3" from="A3" to="NA3" type="collector"/>
    <edge id="NA3_A3" from="NA3" to="A3" type="collector"/>
    <edge id="SB1_B1" from="SB1" to="B1" type="collector"/>
    <edge id="B1_SB1" from="B1" to="SB1" type="collector"/>
    <edge id="B1_B2" from="B1" to="B2" type="collector"/>
    <edge id="B2_B1" from="B2" to="B1" type="collector"/>
    <edge id="B2_B3" from="B2" to="B3" type="collector"/>
    <edge id="B3_B2" from="B3" to="B2" type="collector"/>
    <edge id="B3_NB3" from="B3" to="NB3" type="collector"/>
    <edge id="NB3_B3" from="NB3" to="B3" type="collector"/>
    <edge id="SC1_C1" from="SC1" to="C1" type="collector"/>
    <edge id="C1_SC1" from="C1" to="SC1" type="collector"/>
    <edge id="C1_C2" from="C1" to="C2" type="collector"/>
    <edge id="C2_C1" from="C2" to="C1" type="collector"/>
    <edge id="C2_C3" from="C2" to="C3" type="collector"/>
    <edge id="C3_C2" from="C3" to="C2" type="collector"/>
    <edge id="C3_NC3" from="C3" to="NC3" type="collector"/>
    <edge id="NC3_C3" from="NC3" to="C3" type="collector"/>
    <!-- local streets, rows 1 and 3: 1 lane per direction -->
    <edge id="WA1_A1" from="WA1" to="A1" type="local"/>
    <edge id="A1_WA1" from="A1" to="WA1" type="local"/>
    <edge id="A1_B1" from="A1" to="B1" type="local"/>
    <edge id="B1_A1" from="B1" to="A1" type="local"/>
    <edge id="B1_C1" from="B1" to="C1" type="local"/>
    <edge id="C1_B1" from="C1" to="B1" type="local"/>
    <edge id="C1_EC1" from="C1" to="EC1" type="local"/>
    <edge id="EC1_C1" from="EC1" to="C1" type="local"/>
    <edge id="WA3_A3" from="WA3" to="A3" type="local"/>
    <edge id="A3_WA3" from="A3" to="WA3" type="local"/>
    <edge id="A3_B3" from="A3" to="B3" type="local"/>
    <edge id="B3_A3" from="B3" to="A3" type="local"/>
    <edge id="B3_C3" from="B3" to="C3" type="local"/>
    <edge id="C3_B3" from="C3" to="B3" type="local"/>
    <edge id="C3_EC3" from="C3" to="EC3" type="local"/>
    <edge id="EC3_C3" from="EC3" to="C3" type="local"/>
</edges>
