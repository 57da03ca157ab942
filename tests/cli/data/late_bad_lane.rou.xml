<!-- The flow is fine; the vehicle at t=300, read only after SUMO's first 200 s of routes
     (route-steps), departs on a lane its edge does not have. SUMO stops there, after
     loading: still bad input (exit 2), one line naming the scenario. -->
<routes>
  <flow id="ok" begin="0" end="400" period="10"><route edges="CW_C C_CE"/></flow>
  <vehicle id="bad" depart="300" departLane="5"><route edges="CN_C C_CS"/></vehicle>
</routes>
