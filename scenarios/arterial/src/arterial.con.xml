<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- widening: the inner through lane fans out into the through lane and the left-turn pocket -->
    <connection from="W_K0" to="K0_J1" fromLane="0" toLane="0"/>
    <connection from="W_K0" to="K0_J1" fromLane="1" toLane="1"/>
    <connection from="W_K0" to="K0_J1" fromLane="1" toLane="2"/>
    <connection from="L1_K1" to="K1_J2" fromLane="0" toLane="0"/>
    <connection from="L1_K1" to="K1_J2" fromLane="1" toLane="1"/>
    <connection from="L1_K1" to="K1_J2" fromLane="1" toLane="2"/>
    <connection from="L2_K2" to="K2_J3" fromLane="0" toLane="0"/>
    <connection from="L2_K2" to="K2_J3" fromLane="1" toLane="1"/>
    <connection from="L2_K2" to="K2_J3" fromLane="1" toLane="2"/>
    <connection from="E_L3" to="L3_J3" fromLane="0" toLane="0"/>
    <connection from="E_L3" to="L3_J3" fromLane="1" toLane="1"/>
    <connection from="E_L3" to="L3_J3" fromLane="1" toLane="2"/>
    <connection from="K2_L2" to="L2_J2" fromLane="0" toLane="0"/>
    <connection from="K2_L2" to="L2_J2" fromLane="1" toLane="1"/>
    <connection from="K2_L2" to="L2_J2" fromLane="1" toLane="2"/>
    <connection from="K1_L1" to="L1_J1" fromLane="0" toLane="0"/>
    <connection from="K1_L1" to="L1_J1" fromLane="1" toLane="1"/>
    <connection from="K1_L1" to="L1_J1" fromLane="1" toLane="2"/>
    <!-- pockets: lane 0 right + straight, lane 1 straight, lane 2 left only -->
    <connection from="K0_J1" to="J1_S1" fromLane="0" toLane="0"/>
    <connection from="K0_J1" to="J1_L1" fromLane="0" toLane="0"/>
    <connection from="K0_J1" to="J1_L1" fromLane="1" toLane="1"/>
    <connection from="K0_J1" to="J1_N1" fromLane="2" toLane="0"/>
    <connection from="K1_J2" to="J2_S2" fromLane="0" toLane="0"/>
    <connection from="K1_J2" to="J2_L2" fromLane="0" toLane="0"/>
    <connection from="K1_J2" to="J2_L2" fromLane="1" toLane="1"/>
    <connection from="K1_J2" to="J2_N2" fromLane="2" toLane="1"/>
    <connection from="K2_J3" to="J3_S3" fromLane="0" toLane="0"/>
    <connection from="K2_J3" to="J3_L3" fromLane="0" toLane="0"/>
    <connection from="K2_J3" to="J3_L3" fromLane="1" toLane="1"/>
    <connection from="K2_J3" to="J3_N3" fromLane="2" toLane="0"/>
    <connection from="L3_J3" to="J3_N3" fromLane="0" toLane="0"/>
    <connection from="L3_J3" to="J3_K2" fromLane="0" toLane="0"/>
    <connection from="L3_J3" to="J3_K2" fromLane="1" toLane="1"/>
    <connection from="L3_J3" to="J3_S3" fromLane="2" toLane="0"/>
    <connection from="L2_J2" to="J2_N2" fromLane="0" toLane="0"/>
    <connection from="L2_J2" to="J2_K1" fromLane="0" toLane="0"/>
    <connection from="L2_J2" to="J2_K1" fromLane="1" toLane="1"/>
    <connection from="L2_J2" to="J2_S2" fromLane="2" toLane="1"/>
    <connection from="L1_J1" to="J1_N1" fromLane="0" toLane="0"/>
    <connection from="L1_J1" to="J1_K0" fromLane="0" toLane="0"/>
    <connection from="L1_J1" to="J1_K0" fromLane="1" toLane="1"/>
    <connection from="L1_J1" to="J1_S1" fromLane="2" toLane="0"/>
</connections>
