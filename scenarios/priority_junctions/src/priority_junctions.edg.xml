<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- main road, 2 lanes per direction -->
    <edge id="W_P1" from="W" to="P1" type="main"/>
    <edge id="P1_W" from="P1" to="W" type="main"/>
    <edge id="P1_P2" from="P1" to="P2" type="main"/>
    <edge id="P2_P1" from="P2" to="P1" type="main"/>
    <edge id="P2_P3" from="P2" to="P3" type="main"/>
    <edge id="P3_P2" from="P3" to="P2" type="main"/>
    <edge id="P3_E" from="P3" to="E" type="main"/>
    <edge id="E_P3" from="E" to="P3" type="main"/>
    <!-- upper road, 1 lane per direction -->
    <edge id="QW_Q1" from="QW" to="Q1" type="upper"/>
    <edge id="Q1_QW" from="Q1" to="QW" type="upper"/>
    <edge id="Q1_Q2" from="Q1" to="Q2" type="upper"/>
    <edge id="Q2_Q1" from="Q2" to="Q1" type="upper"/>
    <edge id="Q2_Q3" from="Q2" to="Q3" type="upper"/>
    <edge id="Q3_Q2" from="Q3" to="Q2" type="upper"/>
    <edge id="Q3_QE" from="Q3" to="QE" type="upper"/>
    <edge id="QE_Q3" from="QE" to="Q3" type="upper"/>
    <!-- side street 1 -->
    <edge id="S1_P1" from="S1" to="P1" type="side"/>
    <edge id="P1_S1" from="P1" to="S1" type="side"/>
    <edge id="P1_Q1" from="P1" to="Q1" type="side"/>
    <edge id="Q1_P1" from="Q1" to="P1" type="side"/>
    <!-- side street 2 -->
    <edge id="P2_Q2" from="P2" to="Q2" type="side"/>
    <edge id="Q2_P2" from="Q2" to="P2" type="side"/>
    <edge id="Q2_N2" from="Q2" to="N2" type="side"/>
    <edge id="N2_Q2" from="N2" to="Q2" type="side"/>
    <!-- side street 3 -->
    <edge id="S3_P3" from="S3" to="P3" type="side"/>
    <edge id="P3_S3" from="P3" to="S3" type="side"/>
    <edge id="P3_Q3" from="P3" to="Q3" type="side"/>
    <edge id="Q3_P3" from="Q3" to="P3" type="side"/>
</edges>
