<routes>
  <!-- around the 2 x 2 grid of no_internal.net.xml, whose junctions have no lanes -->
  <route id="square" edges="A0A1 A1B1 B1B0 B0A0"/>
  <flow id="loop" begin="0" end="20" period="4" route="square" departLane="best"/>
</routes>
