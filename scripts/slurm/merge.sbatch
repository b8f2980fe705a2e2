#!/usr/bin/env bash
# The merge of a sharded quadlab sweep (issue 14, item 4): after every task of
# scripts/slurm/sweep.sbatch's array succeeded (submit with --dependency=afterok:ARRAY_JOB_ID,
# as scripts/slurm/submit.sh does), runs
#   quadlab sweep merge PARTS/* --out OUT
# which checks the parts are one spec and version, no cell missing or twice, and writes
# OUT/results.csv, summary.md and the maps, the same bytes as an unsharded run.
#
# PARTS, OUT and QUADLAB (the binary, `quadlab` on the PATH unless given) are the arguments,
# or else from the environment. On a real cluster PARTS must be on a filesystem
# this job's node sees too (it is read here, written by the array's nodes); the merge is
# light (one core, reads the parts' rows once): the site's smallest partition does.
#SBATCH --job-name=quadlab-sweep-merge
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
##SBATCH --partition=cpu
##SBATCH --time=00:30:00
set -euo pipefail

parts=${1:-${PARTS:-}}
out=${2:-${OUT:-}}
quadlab=${3:-${QUADLAB:-quadlab}}
if [ -z "$parts" ] || [ -z "$out" ]; then
  echo "merge.sbatch: usage: sbatch merge.sbatch PARTS OUT [QUADLAB] (or PARTS, OUT in the environment)" >&2
  exit 2
fi
shopt -s nullglob
dirs=("$parts"/*)
if [ ${#dirs[@]} -eq 0 ]; then
  echo "merge.sbatch: no parts in $parts" >&2
  exit 1
fi
echo "merge.sbatch: $quadlab sweep merge (${#dirs[@]} parts of $parts) --out $out" >&2
exec "$quadlab" sweep merge "${dirs[@]}" --out "$out"
