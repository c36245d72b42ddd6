#!/usr/bin/env bash
# A protean sweep as a Slurm job array: array task k of N runs shard k/N of the sweep
# into $OUT/shard-k, and whichever task finishes last merges every shard into
# $OUT/sweep.csv (the same table as `protean sweep` on one machine).
#
#   SWEEP=worlds/sweeps/slip.yaml OUT=runs/slip-cluster \
#     sbatch --array=1-8 --cpus-per-task=4 tools/slurm/sweep.sbatch
#
# Task ids must run 1..N. Run it again the same way to resume: finished runs are skipped.
# PROTEAN names the program (default build/bin/protean under the submit folder).
#SBATCH --job-name=protean-sweep
#SBATCH --output=protean-sweep-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail

: "${SWEEP:?set SWEEP to the sweep file}"
: "${OUT:?set OUT to the sweep folder}"
protean=${PROTEAN:-${SLURM_SUBMIT_DIR:-.}/build/bin/protean}
shards=${SLURM_ARRAY_TASK_COUNT:?submit as a job array: sbatch --array=1-N}
k=${SLURM_ARRAY_TASK_ID}

"$protean" sweep "$SWEEP" --shard "$k/$shards" --out "$OUT/shard-$k" --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet

# The merge needs every shard's folder complete; until then it says what is missing.
folders=()
for i in $(seq 1 "$shards"); do folders+=("$OUT/shard-$i"); done
if "$protean" merge "${folders[@]}" --out "$OUT" >"$OUT/merge-$k.log" 2>&1; then
  echo "task $k merged all $shards shards into $OUT/sweep.csv"
else
  echo "task $k: not every shard is done yet (the last task merges)"
fi
