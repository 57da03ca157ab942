<?xml version="1.0" encoding="UTF-8"?>
<additional>
    <!-- deterministic constant-velocity vehicles: no dawdling, no speed spread -->
    <vType id="cv" vClass="passenger" carFollowModel="Krauss" length="4.5" minGap="2.5" accel="2.6" decel="4.5"
           sigma="0" tau="1.0" maxSpeed="20.00" speedFactor="1" speedDev="0"/>
</additional>
