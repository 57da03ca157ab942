<?xml version="1.0" encoding="UTF-8"?>
<connections>
    <!-- merge: mainline keeps its lanes, the ramp feeds the acceleration lane -->
    <connection from="hw0" to="hw1" fromLane="0" toLane="1"/>
    <connection from="hw0" to="hw1" fromLane="1" toLane="2"/>
    <connection from="hw0" to="hw1" fromLane="2" toLane="3"/>
    <connection from="on_ramp" to="hw1" fromLane="0" toLane="0"/>
    <!-- end of the acceleration lane: lane 0 has no successor, vehicles must merge left -->
    <connection from="hw1" to="hw2" fromLane="1" toLane="0"/>
    <connection from="hw1" to="hw2" fromLane="2" toLane="1"/>
    <connection from="hw1" to="hw2" fromLane="3" toLane="2"/>
    <!-- start of the deceleration lane: lane 0 fans out into lanes 0 and 1 -->
    <connection from="hw2" to="hw3" fromLane="0" toLane="0"/>
    <connection from="hw2" to="hw3" fromLane="0" toLane="1"/>
    <connection from="hw2" to="hw3" fromLane="1" toLane="2"/>
    <connection from="hw2" to="hw3" fromLane="2" toLane="3"/>
    <!-- diverge -->
    <connection from="hw3" to="off_ramp" fromLane="0" toLane="0"/>
    <connection from="hw3" to="hw4" fromLane="1" toLane="0"/>
    <connection from="hw3" to="hw4" fromLane="2" toLane="1"/>
    <connection from="hw3" to="hw4" fromLane="3" toLane="2"/>
</connections>
