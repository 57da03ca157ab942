<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="CW_C" from="CW" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_CW" from="C" to="CW" numLanes="2" speed="13.89" priority="2"/>
    <edge id="CE_C" from="CE" to="C" numLanes="2" speed="13.89" priority="2"/>
    <edge id="C_CE" from="C" to="CE" numLanes="2" speed="13.89" priority="2"/>
    <edge id="CN_C" from="CN" to="C" numLanes="1" speed="11.11" priority="1"/>
    <edge id="C_CN" from="C" to="CN" numLanes="1" speed="11.11" priority="1"/>
    <edge id="CS_C" from="CS" to="C" numLanes="1" speed="11.11" priority="1"/>
    <edge id="C_CS" from="C" to="CS" numLanes="1" speed="11.11" priority="1"/>
</edges>
