<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="main"  numLanes="2" speed="13.89" priority="3"/>
    <type id="minor" numLanes="1" speed="11.11" priority="1"/>
</types>
