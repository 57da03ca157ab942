<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- ring, counter-clockwise, shapes follow the circle -->
    <edge id="RE_RN" from="RE" to="RN" type="ring" shape="30.00,0.00 28.98,7.76 25.98,15.00 21.21,21.21 15.00,25.98 7.76,28.98 0.00,30.00"/>
    <edge id="RN_RW" from="RN" to="RW" type="ring" shape="0.00,30.00 -7.76,28.98 -15.00,25.98 -21.21,21.21 -25.98,15.00 -28.98,7.76 -30.00,0.00"/>
    <edge id="RW_RS" from="RW" to="RS" type="ring" shape="-30.00,0.00 -28.98,-7.76 -25.98,-15.00 -21.21,-21.21 -15.00,-25.98 -7.76,-28.98 0.00,-30.00"/>
    <edge id="RS_RE" from="RS" to="RE" type="ring" shape="0.00,-30.00 7.76,-28.98 15.00,-25.98 21.21,-21.21 25.98,-15.00 28.98,-7.76 30.00,0.00"/>
    <!-- arms -->
    <edge id="AE_RE" from="AE" to="RE" type="arm"/>
    <edge id="RE_AE" from="RE" to="AE" type="arm"/>
    <edge id="AN_RN" from="AN" to="RN" type="arm"/>
    <edge id="RN_AN" from="RN" to="AN" type="arm"/>
    <edge id="AW_RW" from="AW" to="RW" type="arm"/>
    <edge id="RW_AW" from="RW" to="AW" type="arm"/>
    <edge id="AS_RS" from="AS" to="RS" type="arm"/>
    <edge id="RS_AS" from="RS" to="AS" type="arm"/>
    <roundabout nodes="RE RN RW RS" edges="RE_RN RN_RW RW_RS RS_RE"/>
</edges>
