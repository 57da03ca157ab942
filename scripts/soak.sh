#!/usr/bin/env bash
# Soak test: a long run of the bundled default network with its own long demand, sampling
# lgt's resident memory as the simulated time advances.
#
#   scripts/soak.sh [--hours H] [--scale S] [-p PREDICTOR] [--every SECONDS]
#                   [--max-depart-delay SECONDS] [--sumo-only] OUT_DIR
#
# Defaults: 4 simulated hours at scale 2, predictor lane, a sample every 10 s of wall time.
# Writes OUT_DIR/scenario/ (default.net.xml + H hours of randomTrips demand with the
# default scenario's own settings, seed 42), OUT_DIR/run/ (the run folder),
# OUT_DIR/memory.csv (wall_s, sim_s, rss_mb, hwm_mb) and prints a table of resident
# memory per simulated half hour with the growth over the second half of the run.
# --max-depart-delay: SUMO drops a vehicle that could not be inserted for that long (at
# scale 2 the network cannot take the demand, and without it SUMO's queue of vehicles
# waiting to depart grows all run). --sumo-only: the same scenario in plain `sumo`, no lgt,
# sampled the same way (memory-sumo.csv), to tell SUMO's own growth from lgt's.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
hours=4 scale=2 predictor=lane every=10 out="" max_delay="" sumo_only=0
while [ $# -gt 0 ]; do
  case "$1" in
    --hours) hours="$2"; shift 2 ;;
    --scale) scale="$2"; shift 2 ;;
    -p|--predictor) predictor="$2"; shift 2 ;;
    --every) every="$2"; shift 2 ;;
    --max-depart-delay) max_delay="$2"; shift 2 ;;
    --sumo-only) sumo_only=1; shift ;;
    -h|--help) sed -n '2,16p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    -*) echo "soak.sh: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) out="$1"; shift ;;
  esac
done
[ -n "$out" ] || { echo "soak.sh: give an output folder (see --help)" >&2; exit 2; }
lgt="${LGT:-$root/build/cli/lgt}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
end_s=$(awk -v h="$hours" 'BEGIN { printf "%d", h * 3600 }')
scen="$out/scenario"
mkdir -p "$scen"
if [ ! -f "$scen/soak.rou.xml" ]; then
  echo "soak: ${hours} h of demand on the default network -> $scen" >&2
  cp "$root/scenarios/default/default.net.xml" "$scen/soak.net.xml"
  # The default scenario's randomTrips settings (scripts/build_scenarios.sh), longer.
  vtypes="$root/scenarios/default/src/default.vtypes.xml"
  python3 "$SUMO_HOME/tools/randomTrips.py" -n "$scen/soak.net.xml" -o "$scen/soak.trips.xml" \
    -r "$scen/soak.validated.rou.xml" -a "$vtypes" --seed 42 --validate -b 0 -e "$end_s" -p 1.0 --fringe-factor 10 \
    --min-distance 300 --prefix veh \
    --trip-attributes 'type="car" departLane="best" departSpeed="max"' >/dev/null
  # (--validate has put the vehicle type into the trips already)
  duarouter -n "$scen/soak.net.xml" --route-files "$scen/soak.trips.xml" \
    -o "$scen/soak.rou.xml" --seed 42 --no-step-log --ignore-errors >/dev/null
fi
cfg_name=soak
[ -n "$max_delay" ] && cfg_name="soak-mdd$max_delay"
cfg="$scen/$cfg_name.sumocfg"
delay_line=""
[ -n "$max_delay" ] && delay_line="        <max-depart-delay value=\"$max_delay\"/>"
if [ ! -f "$cfg" ]; then
  cat >"$cfg" <<CFG
<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <net-file value="soak.net.xml"/>
        <route-files value="soak.rou.xml"/>
    </input>
    <time>
        <begin value="0"/>
        <end value="$end_s"/>
        <step-length value="0.1"/>
    </time>
    <processing>
        <time-to-teleport value="120"/>
$delay_line
    </processing>
</configuration>
CFG
fi

if [ "$sumo_only" = 1 ]; then
  csv="$out/memory-sumo.csv"
  log="$out/sumo.out"
  echo "soak: sumo alone --scale $scale for ${hours} simulated hours" >&2
  # The step log goes to stdout; stdbuf makes it reach the file as it is written.
  setsid stdbuf -o0 sumo -c "$cfg" --scale "$scale" --step-log.period 100 \
    --no-warnings >"$log" 2>"$out/sumo.err" &
else
  csv="$out/memory.csv"
  log="$out/run.err"
  echo "soak: lgt run -p $predictor --scale $scale for ${hours} simulated hours -> $out/run" >&2
  setsid "$lgt" run "$cfg" -p "$predictor" --scale "$scale" -o "$out/run" \
    --overwrite >"$out/run.out" 2>"$out/run.err" &
fi
pid=$!
echo "wall_s,sim_s,rss_mb,hwm_mb" >"$csv"
trap 'kill -TERM "$pid" 2>/dev/null || true' INT TERM
start=$(date +%s)
while kill -0 "$pid" 2>/dev/null; do
  if [ -r "/proc/$pid/status" ]; then
    rss=$(awk '/^VmRSS/ { print $2 / 1024 }' "/proc/$pid/status" 2>/dev/null || true)
    hwm=$(awk '/^VmHWM/ { print $2 / 1024 }' "/proc/$pid/status" 2>/dev/null || true)
    if [ "$sumo_only" = 1 ]; then  # "Step #1234.00 (...)"
      sim=$(tr '\r' '\n' <"$log" | grep -o 'Step #[0-9]*' | tail -1 | tr -dc '0-9' || true)
    else
      sim=$(tr '\r' '\n' <"$log" | grep -o ' t=[0-9]*s' | tail -1 | tr -dc '0-9' || true)
    fi
    [ -n "$rss" ] && echo "$(($(date +%s) - start)),${sim:-0},$rss,$hwm" >>"$csv"
  fi
  sleep "$every"
done
wait "$pid" || { echo "soak: the run failed, see $log" >&2; exit 1; }
awk -F, -v end="$end_s" 'NR > 1 && $2 > 0 {
    half = int($2 / 1800); rss[half] = $3; if ($3 > peak) peak = $3; n = half
    if ($2 >= end / 2 && mid == "") mid = $3
    last = $3; wall = $1
  }
  END {
    printf "simulated time | resident MB (last sample in the half hour)\n"
    for (h = 0; h <= n; h++) if (h in rss) printf "%4.1f-%4.1f h | %.0f\n", h / 2, (h + 1) / 2, rss[h]
    printf "peak %.0f MB; second half of the run: %.0f -> %.0f MB (%+.1f%%); %d s wall\n",
           peak, mid, last, (mid > 0 ? 100 * (last - mid) / mid : 0), wall
  }' "$csv"
