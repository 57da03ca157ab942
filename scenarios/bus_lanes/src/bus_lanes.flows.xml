<?xml version="1.0" encoding="UTF-8"?>
<!-- bus lines at scale 1: L1 eastbound, L2 westbound, L3 from the north turning east; 20 s dwell -->
<routes>
    <flow id="L1" type="bus" begin="0"  end="300" period="45" from="W_B1"  to="B3_E"  departLane="0" departSpeed="max">
        <stop busStop="bs_B1_B2" duration="20"/>
        <stop busStop="bs_B2_B3" duration="20"/>
    </flow>
    <flow id="L2" type="bus" begin="10" end="300" period="45" from="E_B3"  to="B1_W"  departLane="0" departSpeed="max">
        <stop busStop="bs_B3_B2" duration="20"/>
        <stop busStop="bs_B2_B1" duration="20"/>
    </flow>
    <flow id="L3" type="bus" begin="20" end="300" period="90" from="N2_B2" to="B3_E"  departLane="0" departSpeed="max">
        <stop busStop="bs_B2_B3" duration="20"/>
    </flow>
</routes>
