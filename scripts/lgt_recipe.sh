#!/usr/bin/env bash
# The recipe of the shipped LGT weights: scenarios from sumo-tools' real networks, dataset
# shards, training (resumable), the probabilities' temperature fitted on validation,
# open-loop evaluation on the held-out networks.
#
#   scripts/lgt_recipe.sh [WORK_DIR]        (default: ./data/lgt-recipe)
#
# Every step skips what is already there, and training resumes from its last checkpoint,
# so the recipe can be stopped at any point and run again. Held out whole for test:
# rw_bs3d (Braunschweig city centre, OpenStreetMap) and rw_ramp (a motorway on-ramp);
# rw_cross is left out of training too (its junction and flows are one of bs3d's).
# Environment: LGT (the binary, default build/cli/lgt), TRAIN_MINUTES (the training
# budget: a rerun resumes up to it; default 105), EPOCHS (default 20), RANKS (data-parallel
# training processes of one LibTorch thread each, default 2: on this 2-core machine 1.7x the
# samples/s of one process, where a second LibTorch thread gave 1.1x; each rank holds its
# half of the shards, up to 11.7 GB at loading: RANKS=1 below ~24 GB), FINETUNE_MINUTES (a
# second stage from the first stage's best weights at a lower rate, up to 5 epochs of 30 %
# of the shards; default 25, 0 = none), FINETUNE2_MINUTES (a third stage from the second's
# best weights on seed 3's 15 % of the shards; default 0 = none). The second version of the
# weights was trained in three one-process stages (130 + 80 + 60 min); the shipped weights
# are this script's defaults: the first stage took 1 h 57 min wall for shards, training and
# evaluation on the 2-core machine, the fine-tuning 35 min with collecting its shards again
# (predictor/README.md, "Training recipe"); a fresh run collects once, about 2 h 26 min,
# and 76 s more for the calibration (2026-12-24).
# RECIPE_STOP=data (stop after step 2: scenarios and shards only, as
# scripts/lgt_ablation.sh uses them).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="${1:-data/lgt-recipe}"
lgt="${LGT:-$root/build/cli/lgt}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
scen="$work/scenarios"
data="$work/data"
run="$work/run"
mkdir -p "$scen" "$data" "$run"

test_nets=rw_bs3d,rw_ramp
train_real=(rw_drt rw_corridor rw_highway rw_racing rw_rilsa1 rw_rilsa2 rw_rilsa3 rw_rilsa4)
synthetic=(default grid_signalized priority_junctions highway_ramps arterial bus_lanes
           mixed_classes roundabout lefthand random_net)

echo "recipe: 1/4 scenarios from $SUMO_HOME/tools -> $scen" >&2
"$root/scripts/real_scenarios.sh" "$scen"
cfg() { echo "$scen/$1/$1.sumocfg"; }
real_cfgs=()
for n in "${train_real[@]}"; do real_cfgs+=("$(cfg "$n")"); done

echo "recipe: 2/4 dataset shards -> $data" >&2
collect() { "$lgt" collect --skip-existing -q --test "$test_nets" -o "$data" "$@"; }
# Synthetic networks: one run each, a sample every 2 s per vehicle.
collect "${synthetic[@]}" --seeds 1 --scale 1.0 --period 2
# Real training networks: two runs (seed 1 at the scenario's demand, seed 2 at 1.5 x),
# validation = seed 3 (every 3 s), test = the held-out networks at two densities (bs3d and
# ramp are near capacity at 1.0 and back up above 1.3), every 2 s.
collect "${real_cfgs[@]}" --seeds 1 --scale 1.0 --period 2
collect "${real_cfgs[@]}" --seeds 2 --scale 1.5 --period 2
collect "${real_cfgs[@]}" --seeds 3 --val-seeds 3 --scale 1.0 --period 3
collect "$(cfg rw_bs3d)" "$(cfg rw_ramp)" --seeds 11 --scale 0.7,1.0 --period 2

if [ "${RECIPE_STOP:-}" = data ]; then
  echo "recipe: stopping after the shards (RECIPE_STOP=data)" >&2
  exit 0
fi

echo "recipe: 3/4 training -> $run/lgt.pt" >&2
# One process takes no --ranks (its range starts at 2).
ranks=()
[ "${RANKS:-2}" -gt 1 ] && ranks=(--ranks "${RANKS:-2}")
resume=()
[ -f "$run/lgt.pt" ] && resume=(--resume)
"$lgt" train --data "$data" -o "$run/lgt.pt" "${resume[@]}" --decoder lane --cls-loss ce \
  --epochs "${EPOCHS:-20}" --max-minutes "${TRAIN_MINUTES:-105}" --lr-final 3e-5 \
  --lr-decay-at 0.6 --keep-fraction 0.5 --max-per-shard 15000 --max-val-samples 3000 \
  --seed 1 -j 1 "${ranks[@]}" --log-every 100

best="$run/lgt.best.pt"
if [ "${FINETUNE_MINUTES:-25}" != 0 ]; then
  echo "recipe: 3b/4 fine-tuning from $best -> $run/ft.pt" >&2
  # The fine-tuning adds the rule profiles: per path, three candidates driven by SUMO's
  # car-following rule, with learned confidences (predictor/README.md, "Rule profiles").
  start=(--init "$best" --rule-profiles 3)
  [ -f "$run/ft.pt" ] && start=(--resume)  # continues the fine-tuning, not the first stage
  "$lgt" train --data "$data" -o "$run/ft.pt" "${start[@]}" --epochs 5 \
    --max-minutes "${FINETUNE_MINUTES:-25}" --lr 2e-4 --lr-final 3e-5 --lr-decay-at 0.6 \
    --keep-fraction 0.3 --max-per-shard 10000 --max-val-samples 3000 --seed 2 -j 1 \
    "${ranks[@]}" --log-every 200
  best="$run/ft.best.pt"
fi

if [ "${FINETUNE_MINUTES:-25}" != 0 ] && [ "${FINETUNE2_MINUTES:-0}" != 0 ]; then
  # A third stage on a different half of the shards (seed 3's draw of 15 %), again from
  # the best weights with a fresh optimizer: on validation minFDE6 1.343 -> 1.326, MR6
  # 0.152 -> 0.137 (predictor/README.md, "Training recipe").
  echo "recipe: 3c/4 second fine-tuning from $best -> $run/ft2.pt" >&2
  start=(--init "$best")
  [ -f "$run/ft2.pt" ] && start=(--resume)
  "$lgt" train --data "$data" -o "$run/ft2.pt" "${start[@]}" --epochs 8 \
    --max-minutes "${FINETUNE2_MINUTES}" --lr 2e-4 --lr-final 3e-5 --lr-decay-at 0.6 \
    --keep-fraction 0.15 --max-per-shard 5000 --max-val-samples 3000 --seed 3 -j 1 \
    "${ranks[@]}" --log-every 200
  best="$run/ft2.best.pt"
fi

# The fourth rule variant, which gives way at priority junctions, added untrained: its
# confidence head at zero weights, each path's variant at its starting tenth of the path's
# probability (predictor/README.md, "A fourth rule variant that gives way"). Seconds: with
# 0 epochs lgt train reads one shard and trains on nothing.
if [ "${FINETUNE_MINUTES:-25}" != 0 ]; then
  echo "recipe: adding the give-way rule variant to $best -> $run/giveway.pt" >&2
  "$lgt" train --data "$data" -o "$run/giveway.pt" --init "$best" --rule-profiles 4 \
    --epochs 0 -j 1
  best="$run/giveway.pt"
fi

# The modes' temperature, fitted on validation (about a minute): the shipped file.
echo "recipe: calibrating $best on val/ -> $run/calibrated.pt" >&2
"$lgt" calibrate "$data/val" -m "$best" --every 5 -o "$run/calibrated.pt" --overwrite \
  --json "$run/calibrate.json"
best="$run/calibrated.pt"
echo "recipe: 4/4 evaluation on $test_nets -> $run/eval.json" >&2
"$lgt" eval "$data/test" -m "$best" --every 5 --json "$run/eval.json"
echo "recipe: done; ship with: cp $best predictor/models/lgt_default.pt" >&2
