<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="arterial"  numLanes="3" speed="13.89" priority="3"/>
    <type id="collector" numLanes="2" speed="13.89" priority="2"/>
    <type id="local"     numLanes="1" speed="11.11" priority="1"/>
</types>
