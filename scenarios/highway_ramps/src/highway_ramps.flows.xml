<?xml version="1.0" encoding="UTF-8"?>
<!-- highway_ramps demand at scale 1 (deterministic, equidistant flows); routed by duarouter -->
<routes>
    <flow id="main_car"      type="car"   begin="0" end="300" vehsPerHour="2100" from="hw0"     to="hw4"      departLane="best" departSpeed="max"/>
    <flow id="main_truck"    type="truck" begin="0" end="300" vehsPerHour="240"  from="hw0"     to="hw4"      departLane="0"    departSpeed="max"/>
    <flow id="main_exit"     type="car"   begin="0" end="300" vehsPerHour="360"  from="hw0"     to="off_ramp" departLane="best" departSpeed="max"/>
    <flow id="ramp_car"      type="car"   begin="0" end="300" vehsPerHour="540"  from="on_ramp" to="hw4"      departLane="best" departSpeed="max"/>
    <flow id="ramp_exit"     type="car"   begin="0" end="300" vehsPerHour="60"   from="on_ramp" to="off_ramp" departLane="best" departSpeed="max"/>
</routes>
