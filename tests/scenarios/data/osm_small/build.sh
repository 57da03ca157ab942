#!/bin/sh
# Rebuilds the OSM test scenario from osm_small.osm (needs netconvert and SUMO's tools).
# The committed .net.xml / .rou.xml came from exactly these commands (SUMO 1.15).
set -e
cd "$(dirname "$0")"
export SUMO_HOME=${SUMO_HOME:-/usr/share/sumo}
netconvert --osm-files osm_small.osm -o osm_small.net.xml --geometry.remove --ramps.guess --junctions.join
python3 "$SUMO_HOME/tools/randomTrips.py" -n osm_small.net.xml -o osm_small.trips.xml \
  -r osm_small.rou.xml --seed 1 --validate -b 0 -e 100 -p 2 --fringe-factor 5
rm -f osm_small.trips.xml
