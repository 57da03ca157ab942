<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="motorway" numLanes="3" speed="33.33" priority="5" disallow="pedestrian bicycle"/>
    <type id="ramp"     numLanes="1" speed="22.22" priority="4" disallow="pedestrian bicycle"/>
</types>
