#!/bin/bash
# Data-parallel `lgt train` under Slurm: one rank per Slurm task, across nodes; rank 0
# (the first task, on the first node) hosts the rendezvous and writes the checkpoint.
# The dataset and the checkpoint folder must be on storage every node sees.
#
#   sbatch --nodes=4 --ntasks-per-node=1 --cpus-per-task=8 scripts/slurm_train.sbatch \
#       --data /shared/lgt/data -o /shared/lgt/run/lgt.pt --epochs 12 --max-minutes 600
#
# Everything after the script name is passed to `lgt train`; -j is set to the task's CPUs.
# Resubmitting the same command with --resume continues from the checkpoint (any number
# of nodes). LGT (default: lgt on PATH) names the binary, LGT_MASTER_PORT the port.
#SBATCH --job-name=lgt-train
#SBATCH --ntasks-per-node=1
#SBATCH --time=12:00:00
#SBATCH --output=lgt-train-%j.log
set -euo pipefail
lgt=${LGT:-lgt}
master_host=$(scontrol show hostnames "$SLURM_JOB_NODELIST" | head -n 1)
port=${LGT_MASTER_PORT:-$((20000 + SLURM_JOB_ID % 20000))}
echo "lgt-train: $SLURM_NTASKS ranks on $SLURM_JOB_NUM_NODES nodes, master $master_host:$port"
# One srun step, one lgt per task; SLURM_PROCID is the rank. Single quotes: evaluated by
# each task's shell, not here.
srun --kill-on-bad-exit=1 bash -c '
  exec "$0" train "$@" --world-size "$SLURM_NTASKS" --rank "$SLURM_PROCID" \
      --master "'"$master_host:$port"'" -j "${SLURM_CPUS_PER_TASK:-1}"' "$lgt" "$@"
