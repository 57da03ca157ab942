<?xml version="1.0" encoding="UTF-8"?>
<types>
    <type id="ring" numLanes="1" speed="8.33"  priority="3"/>
    <type id="arm"  numLanes="1" speed="13.89" priority="2"/>
</types>
