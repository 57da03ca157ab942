<?xml version="1.0" encoding="UTF-8"?>
<!-- bus stops on the bus lanes (lane 0) of the avenue -->
<additional>
    <busStop id="bs_B1_B2" lane="B1_B2_0" startPos="220" endPos="250" lines="L1 L3"/>
    <busStop id="bs_B2_B3" lane="B2_B3_0" startPos="220" endPos="250" lines="L1 L3"/>
    <busStop id="bs_B3_B2" lane="B3_B2_0" startPos="220" endPos="250" lines="L2"/>
    <busStop id="bs_B2_B1" lane="B2_B1_0" startPos="220" endPos="250" lines="L2"/>
</additional>
