<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="HW_H1" from="HW" to="H1" type="main"/>
    <edge id="H1_HW" from="H1" to="HW" type="main"/>
    <edge id="H1_H2" from="H1" to="H2" type="main"/>
    <edge id="H2_H1" from="H2" to="H1" type="main"/>
    <edge id="H2_HE" from="H2" to="HE" type="main"/>
    <edge id="HE_H2" from="HE" to="H2" type="main"/>
    <edge id="HS1_H1" from="HS1" to="H1" type="minor"/>
    <edge id="H1_HS1" from="H1" to="HS1" type="minor"/>
    <edge id="H1_H4" from="H1" to="H4" type="minor"/>
    <edge id="H4_H1" from="H4" to="H1" type="minor"/>
    <edge id="H2_H3" from="H2" to="H3" type="minor"/>
    <edge id="H3_H2" from="H3" to="H2" type="minor"/>
    <edge id="H3_HN3" from="H3" to="HN3" type="minor"/>
    <edge id="HN3_H3" from="HN3" to="H3" type="minor"/>
    <edge id="H3_HE3" from="H3" to="HE3" type="minor"/>
    <edge id="HE3_H3" from="HE3" to="H3" type="minor"/>
    <edge id="H4_H3" from="H4" to="H3" type="minor"/>
    <edge id="H3_H4" from="H3" to="H4" type="minor"/>
    <edge id="H4_HN4" from="H4" to="HN4" type="minor"/>
    <edge id="HN4_H4" from="HN4" to="H4" type="minor"/>
    <edge id="HW4_H4" from="HW4" to="H4" type="minor"/>
    <edge id="H4_HW4" from="H4" to="HW4" type="minor"/>
</edges>
