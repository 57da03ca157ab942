<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- streets with bike lanes -->
    <edge id="W1_M11" from="W1" to="M11" type="street"/>
    <edge id="M11_W1" from="M11" to="W1" type="street"/>
    <edge id="M11_M21" from="M11" to="M21" type="street"/>
    <edge id="M21_M11" from="M21" to="M11" type="street"/>
    <edge id="M21_M31" from="M21" to="M31" type="street"/>
    <edge id="M31_M21" from="M31" to="M21" type="street"/>
    <edge id="M31_E1" from="M31" to="E1" type="street"/>
    <edge id="E1_M31" from="E1" to="M31" type="street"/>
    <edge id="W2_M12" from="W2" to="M12" type="street"/>
    <edge id="M12_W2" from="M12" to="W2" type="street"/>
    <edge id="M12_M22" from="M12" to="M22" type="street"/>
    <edge id="M22_M12" from="M22" to="M12" type="street"/>
    <edge id="M22_M32" from="M22" to="M32" type="street"/>
    <edge id="M32_M22" from="M32" to="M22" type="street"/>
    <edge id="M32_E2" from="M32" to="E2" type="street"/>
    <edge id="E2_M32" from="E2" to="M32" type="street"/>
    <!-- shared residential streets -->
    <edge id="S1_M11" from="S1" to="M11" type="residential"/>
    <edge id="M11_S1" from="M11" to="S1" type="residential"/>
    <edge id="M11_M12" from="M11" to="M12" type="residential"/>
    <edge id="M12_M11" from="M12" to="M11" type="residential"/>
    <edge id="M12_N1" from="M12" to="N1" type="residential"/>
    <edge id="N1_M12" from="N1" to="M12" type="residential"/>
    <edge id="S2_M21" from="S2" to="M21" type="residential"/>
    <edge id="M21_S2" from="M21" to="S2" type="residential"/>
    <edge id="M21_M22" from="M21" to="M22" type="residential"/>
    <edge id="M22_M21" from="M22" to="M21" type="residential"/>
    <edge id="M22_N2" from="M22" to="N2" type="residential"/>
    <edge id="N2_M22" from="N2" to="M22" type="residential"/>
    <edge id="S3_M31" from="S3" to="M31" type="residential"/>
    <edge id="M31_S3" from="M31" to="S3" type="residential"/>
    <edge id="M31_M32" from="M31" to="M32" type="residential"/>
    <edge id="M32_M31" from="M32" to="M31" type="residential"/>
    <edge id="M32_N3" from="M32" to="N3" type="residential"/>
    <edge id="N3_M32" from="N3" to="M32" type="residential"/>
</edges>
