<?xml version="1.0" encoding="UTF-8"?>
<!-- one vehicle every 10 s (200 m headway at 20 m/s): nobody ever brakes.
     departSpeed="max" equals maxSpeed, so every vehicle moves at exactly 20 m/s from insertion to arrival. -->
<routes>
    <flow id="cv" type="cv" begin="0" end="280" period="10" from="road" to="road"
          departLane="first" departPos="base" departSpeed="max" arrivalPos="max"/>
</routes>
