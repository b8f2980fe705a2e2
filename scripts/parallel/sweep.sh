#!/usr/bin/env bash
# A quadlab sweep as N shards run by GNU parallel, then their merge (issue 14, item 4):
#
#   scripts/parallel/sweep.sh SPEC N OUT [PARALLEL_OPTION...]
#
# runs, in effect,
#   parallel quadlab sweep SPEC --shard {}/N --out OUT.parts/{} ::: $(seq 0 $((N-1)))
#   quadlab sweep merge OUT.parts/* --out OUT
# and exits non-zero, without merging, if any shard failed (parallel stops starting shards
# after the first failure and lets the running ones finish). OUT/results.csv is then the same
# bytes as `quadlab sweep SPEC --out OUT` would write.
#
# One shard at a time per machine (-j1): each shard already runs its cells on every core of
# its machine. Several machines: PARALLEL_OPTIONs such as
#   --sshlogin :,node1,node2   (or --sshloginfile FILE; `:` is this machine)
# run the shards there over ssh; SPEC, OUT.parts and the binary must then be at the same
# absolute paths on every machine (a shared filesystem), quadlab on their PATH or QUADLAB an
# absolute path to it; the merge runs here. `-j N` runs N shards per machine at once.
#
# Environment: QUADLAB, the binary (default `quadlab` on the PATH; a path is made absolute);
# PARTS overrides OUT.parts; QUADLAB_JOBS, the cells each shard runs at once (--jobs).
set -euo pipefail

# die CODE MESSAGE: 2 for bad arguments, 1 for a failed run (quadlab's exit codes).
die() {
  echo "parallel/sweep.sh: $2" >&2
  exit "$1"
}

[ $# -ge 3 ] || die 2 "usage: $0 SPEC N OUT [PARALLEL_OPTION...]"
command -v parallel >/dev/null || die 2 "parallel not found: install GNU parallel (Debian package parallel)"
spec=$(realpath -e -- "$1") || die 2 "no sweep spec $1"
n=$2
out=$(realpath -m -- "$3")
shift 3
[[ "$n" =~ ^[1-9][0-9]*$ ]] || die 2 "N must be a whole number >= 1 (got '$n')"
parts=$(realpath -m -- "${PARTS:-$out.parts}")
quadlab=${QUADLAB:-quadlab}
if [[ "$quadlab" == */* ]]; then quadlab=$(realpath -e -- "$quadlab") || die 2 "no binary $QUADLAB"; fi
for d in "$parts" "$out"; do
  if [ -e "$d" ] && [ -n "$(ls -A "$d")" ]; then die 2 "$d exists and is not empty: remove it first"; fi
done
mkdir -p "$parts"

jobs=()
if [ -n "${QUADLAB_JOBS:-}" ]; then jobs=(--jobs "$QUADLAB_JOBS"); fi
# -q: the words are passed as they are (paths with spaces), {} being the shard K.
# --halt soon,fail=1: start no shard after a failure; the exit status counts the failures.
if ! parallel -q -j1 --halt soon,fail=1 --tagstring "shard {}/$n" "$@" \
  "$quadlab" sweep "$spec" --shard "{}/$n" --out "$parts/{}" "${jobs[@]}" ::: $(seq 0 $((n - 1))); then
  die 1 "a shard failed (its messages are above, tagged 'shard K/$n'): not merged"
fi
shopt -s nullglob
dirs=("$parts"/*)
[ ${#dirs[@]} -eq "$n" ] || die 1 "$n shards ran but $parts holds ${#dirs[@]} parts"
"$quadlab" sweep merge "${dirs[@]}" --out "$out"
