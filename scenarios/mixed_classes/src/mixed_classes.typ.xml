<?xml version="1.0" encoding="UTF-8"?>
<types>
    <!-- bikeLaneWidth adds a lane 0 with allow="bicycle"; the car lanes then exclude bicycles -->
    <type id="street"      numLanes="2" speed="13.89" priority="2" bikeLaneWidth="1.8" disallow="pedestrian bicycle"/>
    <type id="residential" numLanes="1" speed="8.33"  priority="1" disallow="pedestrian"/>
</types>
