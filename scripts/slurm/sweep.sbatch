#!/usr/bin/env bash
# One shard of a quadlab sweep per task of a Slurm job array (issue 14, item 4; README of
# the sweeps: docs/sweeps-cluster.md). Task K of an array --array=0-(N-1) runs
#   quadlab sweep SPEC --shard K/N --out PARTS/K [--jobs SLURM_CPUS_PER_TASK]
# and scripts/slurm/merge.sbatch, chained with --dependency=afterok on this array, merges the
# N parts. scripts/slurm/submit.sh submits both; by hand:
#   sbatch --array=0-3 scripts/slurm/sweep.sbatch SPEC PARTS
#
# SPEC (the sweep spec), PARTS (the folder of the parts) and QUADLAB (the binary, `quadlab`
# on the PATH unless given) are the arguments, or else from the environment (sbatch exports
# the submitting shell's environment by default). Give absolute paths: the task runs
# in the directory sbatch was called from (or --chdir), on whichever node Slurm picks.
#
# On a real cluster, adapt the lines below (or pass the same options to sbatch / submit.sh):
# - --partition: the site's partition for CPU jobs (`sinfo -s` lists them).
# - --time: a limit above one shard's wall time (cells / N x seconds per cell, see the
#   sweep's timing.csv of a small run); a task past it is killed, and resubmitting resumes it.
# - --cpus-per-task: the cores of one shard; quadlab runs that many cells at once (--jobs).
#   A shard is CPU-bound and needs little memory (rows are streamed), so a node's cores are
#   better spent as several tasks than as one wide one only if the cells are few.
# - PARTS, SPEC and QUADLAB must be on a filesystem every node sees (home, /scratch, ...):
#   each task writes PARTS/K on its node, the merge job reads them all on another.
#SBATCH --job-name=quadlab-sweep
##SBATCH --partition=cpu
##SBATCH --time=01:00:00
##SBATCH --cpus-per-task=8
set -euo pipefail

spec=${1:-${SPEC:-}}
parts=${2:-${PARTS:-}}
quadlab=${3:-${QUADLAB:-quadlab}}
if [ -z "$spec" ] || [ -z "$parts" ]; then
  echo "sweep.sbatch: usage: sbatch --array=0-(N-1) sweep.sbatch SPEC PARTS [QUADLAB] (or SPEC, PARTS in the environment)" >&2
  exit 2
fi
# The shards cover the cells only if the array is 0..N-1 (K is 0-based, N the task count).
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "sweep.sbatch: not a job array task: submit with sbatch --array=0-(N-1)" >&2
  exit 2
fi
if [ "${SLURM_ARRAY_TASK_MIN:-0}" -ne 0 ] ||
  [ "${SLURM_ARRAY_TASK_MAX:-0}" -ne $((SLURM_ARRAY_TASK_COUNT - 1)) ]; then
  echo "sweep.sbatch: the array must be --array=0-(N-1) (got ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?}" \
    "for $SLURM_ARRAY_TASK_COUNT tasks): other ranges or steps leave cells out" >&2
  exit 2
fi

k=$SLURM_ARRAY_TASK_ID
out="$parts/$k"
args=(sweep "$spec" --shard "$k/$SLURM_ARRAY_TASK_COUNT" --out "$out")
if [ -n "${SLURM_CPUS_PER_TASK:-}" ]; then args+=(--jobs "$SLURM_CPUS_PER_TASK"); fi
# A task that was requeued (node failure, preemption) or resubmitted (RESUME=1 submit.sh)
# finds its part started: it resumes it. `quadlab sweep --resume` continues only the same
# spec, version and shard, and a fresh submission starts from an empty PARTS (submit.sh
# refuses an existing one). Slurm's SIGTERM at the time limit or on scancel reaches quadlab
# (exec), which stops at its next cell and leaves the part resumable.
if [ -e "$out" ]; then args+=(--resume); fi
mkdir -p "$parts"
echo "sweep.sbatch: task $k of $SLURM_ARRAY_TASK_COUNT on $(hostname -s): $quadlab ${args[*]}" >&2
exec "$quadlab" "${args[@]}"
