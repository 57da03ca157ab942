<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <!-- speed limit 25 m/s is above the vehicles' maxSpeed (20 m/s), so nobody is limited by the lane -->
    <edge id="road" from="start" to="end" numLanes="1" speed="25.00" priority="1"/>
</edges>
