#!/usr/bin/env bash
# Submit a quadlab sweep to Slurm as N shards and their merge (issue 14, item 4):
#
#   scripts/slurm/submit.sh SPEC N OUT [SBATCH_OPTION...]
#
# submits scripts/slurm/sweep.sbatch as the job array --array=0-(N-1) (task K runs shard K/N
# into OUT.parts/K) and scripts/slurm/merge.sbatch with --dependency=afterok on the array (it
# runs only if every task succeeded, and is cancelled if one failed), then prints the two job
# ids on one line, "ARRAY_ID MERGE_ID" (e.g. `read array merge < <(submit.sh ...)`; then
# `squeue -j $array,$merge`). The result is OUT/results.csv, summary.md, sweep.toml; the
# tasks' logs are in OUT.logs/.
#
# Environment: QUADLAB, the binary (default `quadlab` on the PATH; a path is made absolute);
# PARTS and LOGS override OUT.parts and OUT.logs; CPUS_PER_TASK, the cores of each shard
# (sbatch --cpus-per-task, passed to quadlab as --jobs); RESUME=1 resubmits into existing
# parts (each task resumes its shard) instead of refusing them.
# SBATCH_OPTIONs (e.g. --partition=cpu --time=2:00:00 --account=proj) go to both jobs; sbatch
# also reads SBATCH_PARTITION, SBATCH_TIMELIMIT, SBATCH_ACCOUNT from the environment.
# On a real cluster SPEC, OUT, the parts and QUADLAB must be on a filesystem that every node
# sees: run this from the login node in a folder on it (docs/sweeps-cluster.md).
set -euo pipefail

die() {
  echo "submit.sh: $*" >&2
  exit 2
}

[ $# -ge 3 ] || die "usage: $0 SPEC N OUT [SBATCH_OPTION...]"
here=$(cd "$(dirname "$0")" && pwd)
spec=$(realpath -e -- "$1") || die "no sweep spec $1"
n=$2
out=$(realpath -m -- "$3")
shift 3
[[ "$n" =~ ^[1-9][0-9]*$ ]] || die "N must be a whole number >= 1 (got '$n')"
command -v sbatch >/dev/null || die "sbatch not found: install Slurm's clients (Debian package slurm-client)"

parts=$(realpath -m -- "${PARTS:-$out.parts}")
logs=$(realpath -m -- "${LOGS:-$out.logs}")
quadlab=${QUADLAB:-quadlab}
if [[ "$quadlab" == */* ]]; then quadlab=$(realpath -e -- "$quadlab") || die "no binary $QUADLAB"; fi
if [ "${RESUME:-0}" != 1 ]; then
  for d in "$parts" "$out"; do
    if [ -e "$d" ] && [ -n "$(ls -A "$d")" ]; then
      die "$d exists and is not empty: remove it, or RESUME=1 to resume its shards"
    fi
  done
fi
mkdir -p "$parts" "$logs"

# The jobs get SPEC, PARTS, OUT and QUADLAB as arguments, so an --export= option in the
# SBATCH_OPTIONs does not lose them; CPUS_PER_TASK sizes the array's tasks only.
array_opts=(--array="0-$((n - 1))" --output="$logs/sweep-%A_%a.out")
if [ -n "${CPUS_PER_TASK:-}" ]; then array_opts+=(--cpus-per-task="$CPUS_PER_TASK"); fi
# --parsable prints "JOBID" or "JOBID;CLUSTER".
array=$(sbatch --parsable "${array_opts[@]}" "$@" "$here/sweep.sbatch" "$spec" "$parts" "$quadlab")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes \
  --output="$logs/merge-%j.out" "$@" "$here/merge.sbatch" "$parts" "$out" "$quadlab") || {
  scancel "$array" || true
  die "the merge job was refused: cancelled the array job $array"
}
merge=${merge%%;*}
echo "submit.sh: array job $array ($n shards of $spec into $parts), merge job $merge into $out" >&2
echo "$array $merge"
