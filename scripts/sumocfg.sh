# shellcheck shell=bash
# Sourced by scripts/build_scenarios.sh and scripts/real_scenarios.sh: the one layout of a
# scenario's .sumocfg.
#
# sumocfg_xml COMMENT NET ROUTES ADDITIONALS END STEP TELEPORT SEED: the file on stdout.
# COMMENT goes inside <!-- --> (may span lines); ROUTES / ADDITIONALS comma-separated
# (ADDITIONALS may be empty: no additional-files line).
sumocfg_xml() {
    local comment="$1" net="$2" routes="$3" adds="$4" end="$5" step="$6" teleport="$7"
    local seed="$8" addline=""
    [[ -n $adds ]] && addline="
        <additional-files value=\"$adds\"/>"
    cat <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<!-- $comment -->
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/sumoConfiguration.xsd">
    <input>
        <net-file value="$net"/>
        <route-files value="$routes"/>$addline
    </input>
    <time>
        <begin value="0"/>
        <end value="$end"/>
        <step-length value="$step"/>
    </time>
    <processing>
        <time-to-teleport value="$teleport"/>
        <collision.action value="teleport"/>
    </processing>
    <random_number>
        <seed value="$seed"/>
    </random_number>
    <report>
        <no-step-log value="true"/>
    </report>
</configuration>
EOF
}
