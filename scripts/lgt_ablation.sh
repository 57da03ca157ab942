#!/usr/bin/env bash
# Table II of the paper (ablations) on the recipe's data: the full model and one row per
# removed component, two seeds each, all at one budget, then `lgt eval` on the held-out
# networks (rw_bs3d, rw_ramp) and the table.
#
#   scripts/lgt_ablation.sh [WORK_DIR]        (default: ./data/lgt-recipe)
#
# Shares WORK_DIR with scripts/lgt_recipe.sh: the scenarios and shards are built by it
# (RECIPE_STOP=data) when missing. Runs go to WORK_DIR/ablation/abl_<row>[_s2]/; a run
# with an eval.json is skipped and an unfinished one resumes from its checkpoint, so the
# script can be stopped and started again. Seed 1 of every row runs before any seed 2.
# Environment: LGT (the binary, default build/cli/lgt), EPOCHS (default 3),
# KEEP_FRACTION (default 0.06), MAX_MINUTES (per run, default 30), ROWS (default all:
# full no_rpe_bias no_spd no_local_attention), SEEDS (default "1 2"), STORE (default
# results/lgt_ablation.json: every finished run's metrics are added to it, so the table
# can hold seeds that were trained on another machine).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
work="${1:-data/lgt-recipe}"
lgt="${LGT:-$root/build/cli/lgt}"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
data="$work/data"
runs="$work/ablation"
mkdir -p "$runs"

if [ ! -d "$data/test" ]; then
  RECIPE_STOP=data LGT="$lgt" "$root/scripts/lgt_recipe.sh" "$work"
fi

flags_of() {
  case "$1" in
    full) ;;
    no_rpe_bias) echo --no-rpe-bias ;;
    no_spd) echo --no-spd ;;
    no_local_attention) echo --no-local-attention ;;
    *) echo "error: lgt_ablation.sh: unknown row '$1'" >&2; exit 2 ;;
  esac
}

rows=(${ROWS:-full no_rpe_bias no_spd no_local_attention})
for seed in ${SEEDS:-1 2}; do
  for row in "${rows[@]}"; do
    dir="$runs/abl_$row"
    [ "$seed" = 1 ] || dir="${dir}_s$seed"
    [ -f "$dir/eval.json" ] && continue
    mkdir -p "$dir"
    resume=()
    [ -f "$dir/lgt.pt" ] && resume=(--resume)
    echo "ablation: $row seed $seed -> $dir" >&2
    # shellcheck disable=SC2046 # the row's flags are words
    "$lgt" train --data "$data" -o "$dir/lgt.pt" "${resume[@]}" --decoder lane \
      --cls-loss ce --epochs "${EPOCHS:-3}" --max-minutes "${MAX_MINUTES:-30}" \
      --keep-fraction "${KEEP_FRACTION:-0.06}" --max-per-shard 10000 \
      --max-val-samples 2000 --seed "$seed" -j 1 --log-every 200 $(flags_of "$row")
    "$lgt" eval "$data/test" -m "$dir/lgt.best.pt" -p lgt --every 10 -j 1 \
      --json "$dir/eval.json"
  done
done
"$root/scripts/ablation_table.py" "$runs" --store "${STORE:-$root/results/lgt_ablation.json}"
