#!/usr/bin/env bash
# Build lgt scenarios on the real-world networks that Debian's sumo-tools ships.
#
#   scripts/real_scenarios.sh [--force] [--verify] OUT_DIR [NAME ...]
#
# NAME (default: all) is one of
#   bs3d drt corridor highway ramp cross racing rilsa1 rilsa2 rilsa3 rilsa4
# (a leading rw_ is accepted).  Each becomes OUT_DIR/rw_<name>/rw_<name>.sumocfg, which
# `lgt run`, `lgt collect` and `lgt suite` take as a path; lgt names the scenario after the
# file (rw_<name>).  The networks come from $SUMO_HOME/tools/game/{bs3d,DRT,corridor,highway,
# ramp,cross,racing} and $SUMO_HOME/tools/sumolib/scenario/scenarios/RealWorld/RiLSA_example1-4
# and are referenced there by absolute path, not copied; only what this script generates
# (demand, fixed-time programs for the games' hand-switched traffic lights, the sumocfg)
# lives in OUT_DIR.  No other network of sumo-tools is read: the others are kept aside for
# independent evaluation.
#
# Demand: a network's own demand where it has one (RiLSA: the guideline's counted flows;
# games: their route files), plus randomTrips.py + duarouter traffic (seed 42, cars with
# some trucks and buses, fringe starts, --validate) where the own demand is missing (DRT has
# only taxi passengers) or drives one small part of the net or no turns.  Every sumocfg has
# seed 42, time-to-teleport 120 s and an end of 400-900 s; density and randomness are varied
# at run time with `lgt collect --seeds ... --scale ...` (SUMO --seed / --scale).
# What every network gets, and how it was checked: scripts/README.md.
#
# Idempotent: a scenario whose sumocfg exists is skipped; --force rebuilds it.  A scenario is
# built in OUT_DIR/.rw_<name>.partial and moved into place when complete.
# --verify   run each scenario once with plain sumo (step 0.1 s, as lgt) and print inserted
#            vehicles, peak running vehicles, teleports and wall time.
# Progress goes to stderr.  Exit 2 (one "error:" line) when SUMO_HOME/tools, a network, a
# tool or an argument is missing or wrong; 1 when a SUMO tool fails.
#
# Needs: sumo, duarouter, python3 (only to run SUMO's randomTrips.py), sumo-tools.
set -euo pipefail
# shellcheck source=scripts/sumocfg.sh
source "$(dirname "${BASH_SOURCE[0]}")/sumocfg.sh"

export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
TOOLS="$SUMO_HOME/tools"
GAME="$TOOLS/game"
RILSA="$TOOLS/sumolib/scenario/scenarios/RealWorld"
SEED=42        # randomTrips / duarouter seed and the sumo seed in every sumocfg
TELEPORT=120   # time-to-teleport [s], as in the bundled scenarios
GREEN=30       # [s] for the phases the games hold until the player switches (>= 1000 s)

ALL=(bs3d drt corridor highway ramp cross racing rilsa1 rilsa2 rilsa3 rilsa4)

die() { echo "error: $*" >&2; exit 2; }
log() { echo "real_scenarios: ${NAME:+rw_$NAME: }$*" >&2; }

FORCE=0
VERIFY=0
OUT=""
WANT=()
for arg in "$@"; do
    case "$arg" in
        --force) FORCE=1 ;;
        --verify) VERIFY=1 ;;
        -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
        -*) die "unknown option: $arg (see --help)" ;;
        *) if [[ -z $OUT ]]; then OUT="$arg"; else WANT+=("${arg#rw_}"); fi ;;
    esac
done
[[ -n $OUT ]] || die "no OUT_DIR given (usage: scripts/real_scenarios.sh [--force] [--verify] OUT_DIR [NAME ...])"
[[ ${#WANT[@]} -eq 0 ]] && WANT=("${ALL[@]}")
for w in "${WANT[@]}"; do
    [[ " ${ALL[*]} " == *" $w "* ]] || die "unknown network '$w' (choose from: ${ALL[*]})"
done

[[ -d $TOOLS ]] || die "$TOOLS not found: install sumo-tools or set SUMO_HOME"
for tool in sumo duarouter python3; do
    command -v "$tool" >/dev/null || die "missing tool: $tool"
done
[[ -f $TOOLS/randomTrips.py ]] || die "missing $TOOLS/randomTrips.py (sumo-tools)"

# The source files of every wanted network must exist before anything is built.
sources_of() {
    case "$1" in
        bs3d) echo "$GAME/bs3d/bs.net.xml $GAME/bs3d/bs3d.rou.xml" ;;
        drt) echo "$GAME/DRT/osm.net.xml" ;;
        corridor) echo "$GAME/corridor/corridor.net.xml $GAME/corridor/corridor.rou.xml" ;;
        highway) echo "$GAME/highway/highway.net.xml $GAME/highway/highway.rou.xml" ;;
        ramp) echo "$GAME/ramp/ramp.net.xml $GAME/ramp/ramp.rou.xml" ;;
        cross) echo "$GAME/cross/cross.net.xml $GAME/cross/cross.rou.xml" ;;
        racing) echo "$GAME/racing/spreewaldring.net.xml $GAME/racing/rerouter.add.xml" ;;
        rilsa[1-4]) local d="$RILSA/RiLSA_example${1#rilsa}" n="${1#rilsa}"
                    echo "$d/rilsa$n.net.xml $d/genroutes.rou.xml $d/vtypes.add.xml $d/rilsa${n}_tls.add.xml" ;;
    esac
}
for w in "${WANT[@]}"; do
    for f in $(sources_of "$w"); do
        [[ -f $f ]] || die "network '$w': $f not found (sumo-tools incomplete?)"
    done
done

mkdir -p "$OUT" || die "cannot create $OUT"
OUT="$(cd "$OUT" && pwd)"

# ---------------------------------------------------------------------------------------
# helpers (run inside the scenario's build folder)
# ---------------------------------------------------------------------------------------

# SUMO writes "generated on <date> <time> by ..." into its outputs; drop the timestamp.
strip_header() {
    sed -i -E 's/^<!-- generated on [^ ]+ [^ ]+ by /<!-- generated by /' "$@"
}

# Vehicle types of the random demand (duarouter copies the used ones into the routes).
write_vtypes() {
    cat > rw.vtypes.xml <<'EOF'
<additional>
    <vType id="rw_car" vClass="passenger"/>
    <vType id="rw_truck" vClass="truck" length="12.0" maxSpeed="25.0"/>
    <vType id="rw_bus" vClass="bus" length="12.0" maxSpeed="22.0"/>
</additional>
EOF
}

# random_demand NET END PERIOD_S MIN_DISTANCE_M [randomTrips options...]
# Cars every PERIOD_S, trucks every 8 x PERIOD_S and buses every 25 x PERIOD_S, departing
# 0..END on fringe edges (fringe factor 10), each trip validated, then routed by duarouter
# into rw.random.rou.xml.
random_demand() {
    local net="$1" end="$2" period="$3" mind="$4"; shift 4
    local cls per tag files=()
    write_vtypes
    for cls in car:1 truck:8 bus:25; do
        tag="${cls%%:*}"
        per="$(awk -v p="$period" -v f="${cls#*:}" 'BEGIN { printf "%g", p * f }')"
        python3 "$TOOLS/randomTrips.py" -n "$net" -a rw.vtypes.xml --seed "$SEED" \
            -b 0 -e "$end" -p "$per" --fringe-factor 10 --min-distance "$mind" \
            --vclass "${tag/car/passenger}" --prefix "${tag}_" \
            --trip-attributes "type=\"rw_$tag\" departLane=\"best\" departSpeed=\"max\"" \
            --validate -o "_build.$tag.trips.xml" -r "_build.$tag.rou.xml" "$@" >/dev/null 2>_build.log \
            || { cat _build.log >&2; echo "error: randomTrips.py failed ($tag)" >&2; exit 1; }
        # --validate rewrites the trips through duarouter, vTypes included: keep them once
        sed -i '/<vType /d' "_build.$tag.trips.xml"
        files+=("_build.$tag.trips.xml")
    done
    duarouter -n "$net" --route-files "$(IFS=,; echo "${files[*]}")" \
        --additional-files rw.vtypes.xml --output-file rw.random.rou.xml \
        --alternatives-output _build.alt.xml --seed "$SEED" --no-step-log \
        --xml-validation never >/dev/null 2>_build.log \
        || { cat _build.log >&2; echo "error: duarouter failed" >&2; exit 1; }
    rm -f _build.* rw.vtypes.xml
    strip_header rw.random.rou.xml
    [[ $(grep -c '<vehicle ' rw.random.rou.xml) -gt 0 ]] || { echo "error: no random vehicles" >&2; exit 1; }
    log "random demand: $(grep -c '<vehicle ' rw.random.rou.xml) vehicles (cars every ${period} s)"
}

# game_tls NET [GREEN_S ...]: the games keep a light in one phase until the player switches
# it (phases of 1000 s and more; bs3d has one program per phase).  Write rw.tls.add.xml with
# one fixed-time program "rw" per such light (loaded last, so SUMO runs it): every program of
# the light, phases in file order, the k-th long phase of a light cut to the k-th GREEN_S
# (the list repeats; default $GREEN s).
game_tls() {
    local net="$1"; shift
    local greens="${*:-$GREEN}"
    {
        echo "<additional>"
        echo "    <!-- generated by scripts/real_scenarios.sh from $net: hand-switched game lights as fixed-time programs -->"
        awk -v GREENS="$greens" '
            /<tlLogic / {
                match($0, /id="[^"]*"/); cur = substr($0, RSTART + 4, RLENGTH - 5); inblk = 1
                if (!(cur in seen)) { seen[cur] = 1; order[++n] = cur; nlong[cur] = 0 }
                next
            }
            inblk && /<phase / {
                match($0, /duration="[^"]*"/); d = substr($0, RSTART + 10, RLENGTH - 11) + 0
                line = $0
                if (d >= 1000) {
                    g = green[nlong[cur]++ % ng + 1]; long[cur] = 1
                    sub(/duration="[^"]*"/, "duration=\"" g "\"", line)
                }
                phases[cur] = phases[cur] line "\n"
                next
            }
            /<\/tlLogic>/ { inblk = 0 }
            BEGIN { ng = split(GREENS, green, " ") }
            END {
                for (i = 1; i <= n; i++) {
                    if (!(order[i] in long)) continue
                    printf "    <tlLogic id=\"%s\" type=\"static\" programID=\"rw\" offset=\"0\">\n%s    </tlLogic>\n", order[i], phases[order[i]]
                }
            }' "$net"
        echo "</additional>"
    } > rw.tls.add.xml
    grep -q '<tlLogic' rw.tls.add.xml || { echo "error: $net has no hand-switched light" >&2; exit 1; }
    log "fixed-time programs for $(grep -c '<tlLogic' rw.tls.add.xml) game light(s), greens ${greens// /\/} s"
}

# write_cfg END NET ROUTES ADDITIONALS WHY: the scenario's sumocfg (ROUTES / ADDITIONALS
# comma-separated, relative to the folder or absolute; ADDITIONALS may be empty).
write_cfg() {
    local version
    version="$(sumo --version | sed -n '1s/.*Version \([^ ]*\).*/\1/p')"  # reads it all: no SIGPIPE
    sumocfg_xml "generated by scripts/real_scenarios.sh from $SUMO_HOME/tools (SUMO $version):
     $5
     demand at scale 1: set density at run time with the scale option (lgt run / lgt collect / sumo)" \
        "$2" "$3" "$4" "$1" 0.1 "$TELEPORT" "$SEED" > "rw_$NAME.sumocfg"
}

# ---------------------------------------------------------------------------------------
# networks
# ---------------------------------------------------------------------------------------

# bs3d: Braunschweig (OSM), 205 junctions.  The game's flows (cars, buses, trucks) cross its
# one signalized junction, whose four programs the player switches; random demand covers
# the rest of the town.  The game's flows start on 66 m edges right before the junction,
# all on lane 0 (SUMO's default): a red phase fills that lane and insertion backs up, so
# they get departLane="best" (a 2.6 kB copy, rw.game.rou.xml).
build_bs3d() {
    local net="$GAME/bs3d/bs.net.xml"
    game_tls "$net" 35 10   # programs 0-3: through, protected left, through, protected left
    sed 's/<flow /<flow departLane="best" /' "$GAME/bs3d/bs3d.rou.xml" > rw.game.rou.xml
    random_demand "$net" 600 3 400
    write_cfg 600 "$net" "rw.game.rou.xml,rw.random.rou.xml" rw.tls.add.xml \
        "game/bs3d: the game's flows through its signalized junction (fixed-time here) + random demand on the whole town"
}

# drt: Berlin-Adlershof (OSM), 661 junctions.  Its game demand is taxi passengers and one
# player-driven DRT bus, which plain libsumo cannot use: random car/truck/bus demand only.
# The net's own traffic lights stay on (the game switches them off).
build_drt() {
    local net="$GAME/DRT/osm.net.xml"
    random_demand "$net" 900 1.5 800
    write_cfg 900 "$net" rw.random.rou.xml "" \
        "game/DRT: network only; random demand (the game's taxi rides are not used)"
}

# corridor: three signalized junctions in a row, hand-switched.  The game's 36000 s of
# jtrrouter demand drives straight only; random demand adds turns.
build_corridor() {
    local net="$GAME/corridor/corridor.net.xml"
    game_tls "$net"
    random_demand "$net" 600 15 300
    write_cfg 600 "$net" "$GAME/corridor/corridor.rou.xml,rw.random.rou.xml" rw.tls.add.xml \
        "game/corridor: the game's straight-through demand + random turning demand, game lights fixed-time"
}

# highway: a motorway interchange near Bremen (OSM).  The game's flows merge from one ramp
# (metered by a hand-switched light); random demand uses the whole interchange.
build_highway() {
    local net="$GAME/highway/highway.net.xml"
    game_tls "$net" 10 30   # ramp meter: 10 s red, 30 s green
    random_demand "$net" 600 3 800
    write_cfg 600 "$net" "$GAME/highway/highway.rou.xml,rw.random.rou.xml" rw.tls.add.xml \
        "game/highway: the game's ramp merge flows (ramp meter fixed-time) + random demand on the interchange"
}

# ramp: motorway with an off-ramp and a metered on-ramp; the game's flows rise at 200 and
# 300 s and cover the whole net.
build_ramp() {
    local net="$GAME/ramp/ramp.net.xml"
    game_tls "$net" 30 10   # ramp meter: 30 s green, 10 s red
    write_cfg 400 "$net" "$GAME/ramp/ramp.rou.xml" rw.tls.add.xml \
        "game/ramp: the game's own flows, ramp meter fixed-time"
}

# cross: one signalized X junction with its own (sensible) fixed-time program in the net;
# the game's cross.tls.add.xml (hand-switched) is left out.
build_cross() {
    local net="$GAME/cross/cross.net.xml"
    write_cfg 600 "$net" "$GAME/cross/cross.rou.xml" "" \
        "game/cross: the game's own flows (straight, left, right), the net's fixed-time light"
}

# racing: the Spreewaldring race track, 2 wide lanes for vClass vip; the game's rerouters
# send cars round and round.  The game has 13 cars and a keyboard-driven ego: here 30 cars
# of the game's type start one every 3 s and then lap until the end.
build_racing() {
    local net="$GAME/racing/spreewaldring.net.xml"
    cat > rw.racing.rou.xml <<'EOF'
<routes>
    <!-- generated by scripts/real_scenarios.sh: the racing game's car type, 30 cars that lap
         (rerouter.add.xml) until the end; the game's keyboard-driven ego is left out -->
    <vType id="racecar" vClass="vip" speedDev="0.3" emergencyDecel="9" minGap="0"/>
    <flow id="cars" type="racecar" begin="0" period="3" number="30" departPos="last"
          departSpeed="0" from="172927499#1" to="172927073#5"/>
</routes>
EOF
    write_cfg 600 "$net" rw.racing.rou.xml "$GAME/racing/rerouter.add.xml" \
        "game/racing: 30 race cars lapping (the game's rerouters), no ego"
}

# rilsaN: the RiLSA guideline examples, one signalized junction each with its signal program
# and counted flows (cars PKW and trucks LKW, one hour, routed by duarouter in sumo-tools).
build_rilsa() {
    local n="$1" d="$RILSA/RiLSA_example$1"
    write_cfg 900 "$d/rilsa$n.net.xml" "$d/genroutes.rou.xml" "$d/vtypes.add.xml,$d/rilsa${n}_tls.add.xml" \
        "RealWorld/RiLSA_example$n: the example's counted flows and signal program, first 900 s of the hour"
}
build_rilsa1() { build_rilsa 1; }
build_rilsa2() { build_rilsa 2; }
build_rilsa3() { build_rilsa 3; }
build_rilsa4() { build_rilsa 4; }

# ---------------------------------------------------------------------------------------

# verify: one plain sumo run (lgt's step length); inserted, peak running, teleports, wall.
verify() {
    local cfg="$1" t0 t1 stats peak
    t0=$(date +%s.%N)
    stats="$(sumo -c "$cfg" --step-length 0.1 --xml-validation never --no-warnings \
        --duration-log.statistics --summary-output "$OUT/.verify.summary.xml" 2>&1)"
    t1=$(date +%s.%N)
    peak="$(sed -n 's/.* running="\([0-9]*\)".*/\1/p' "$OUT/.verify.summary.xml" | sort -n | tail -1)"
    rm -f "$OUT/.verify.summary.xml"
    log "verify: inserted $(sed -n 's/^ *Inserted: \([0-9]*\).*/\1/p' <<<"$stats"), peak running $peak," \
        "teleports $(sed -n 's/^ *Teleports: \([0-9]*\).*/\1/p' <<<"$stats" | grep . || echo 0)," \
        "$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }') s wall"
}

for NAME in "${WANT[@]}"; do
    dir="$OUT/rw_$NAME"
    cfg="$dir/rw_$NAME.sumocfg"
    if [[ -f $cfg && $FORCE -eq 0 ]]; then
        log "exists, skipped ($cfg; --force rebuilds)"
    else
        log "building"
        part="$OUT/.rw_$NAME.partial"
        rm -rf "$part"
        mkdir -p "$part"
        (cd "$part" && "build_$NAME")
        rm -rf "$dir"
        mv "$part" "$dir"
        log "built $cfg"
    fi
    [[ $VERIFY -eq 1 ]] && verify "$cfg"
done
NAME=""
log "done: ${#WANT[@]} scenario(s) in $OUT"
