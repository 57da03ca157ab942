#!/usr/bin/env bash
# cmake --install gives a relocatable lgt: install to a scratch prefix, move the prefix,
# and the moved binary runs its bundled default scenario with the shipped LGT weights
# from the moved share/lgt (not from the source tree).
#   install_relocatable.sh BUILD_DIR
# The prefix lies outside the build tree (a binary inside it may fall back on the source
# tree, which is what this test must rule out).
set -euo pipefail
build="$1"
work="$(mktemp -d "${TMPDIR:-/tmp}/lgt-install.XXXXXX")"
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/first" >/dev/null
mv "$work/first" "$work/moved"
lgt="$work/moved/bin/lgt"
test -x "$lgt"
test -f "$work/moved/share/lgt/predictor/models/lgt_default.pt"
test -f "$work/moved/share/lgt/scenarios/suites/default.json"
# The default scenario and the default predictor (the shipped weights), 20 s simulated.
"$lgt" run --end 20 -q -o "$work/run" >"$work/run.out" 2>"$work/run.err"
scenario=$(python3 -c 'import json,sys; m=json.load(open(sys.argv[1]))["manifest"]; print(m["sumocfg"], m["predictor"])' "$work/run/metrics.json")
echo "installed run: $scenario"
case "$scenario" in
  "$work/moved/share/lgt/scenarios/default/default.sumocfg lgt") ;;
  *) echo "the moved lgt ran '$scenario', expected the moved prefix's default with lgt" >&2; exit 1 ;;
esac
# A bundled scenario by name, and a suite manifest resolved from the moved prefix.
"$lgt" collect ci_small --end 10 --period 5 -q -o "$work/shards" >/dev/null
# Without its resources the binary says where it looked.
rm -rf "$work/moved/share/lgt"
if "$lgt" run --end 5 -q -o "$work/run2" 2>"$work/missing.err"; then
  echo "ran without its resources" >&2; exit 1
fi
grep -q "not found: looked in $work/moved/share/lgt" "$work/missing.err"
echo "relocatable install ok"
