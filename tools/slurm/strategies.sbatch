#!/usr/bin/env bash
# protean strategies as a Slurm job array: array task k of N runs shard k/N of the study
# into $OUT/shard-k, and whichever task finishes last writes the report (strategies.csv,
# strategies.md, pareto.png) into $OUT from every shard's folder.
#
#   WORLD=worlds/paper_empty.yaml OUT=runs/strategies-cluster \
#     sbatch --array=1-8 --cpus-per-task=4 tools/slurm/strategies.sbatch
#
# STUDY passes further options to every task (the same for all of them), e.g.
# STUDY="--engine bullet --points fto:1,additional_waypoints:1 --repeat 2". Task ids must
# run 1..N. Run it again the same way to resume: finished runs are skipped.
# PROTEAN names the program (default build/bin/protean under the submit folder).
# COMMAND=team runs the team study the same way (protean team; team.csv, team.md, team.png):
#   COMMAND=team WORLD=worlds/team_paper.yaml OUT=runs/team-cluster sbatch --array=1-8 tools/slurm/strategies.sbatch
#SBATCH --job-name=protean-strategies
#SBATCH --output=protean-strategies-%A_%a.out
#SBATCH --cpus-per-task=1
set -euo pipefail

: "${WORLD:?set WORLD to the scenario file}"
: "${OUT:?set OUT to the study folder}"
protean=${PROTEAN:-${SLURM_SUBMIT_DIR:-.}/build/bin/protean}
command=${COMMAND:-strategies}
case "$command" in strategies | team) ;; *) echo "COMMAND: expected strategies or team, found '$command'" >&2; exit 2 ;; esac
shards=${SLURM_ARRAY_TASK_COUNT:?submit as a job array: sbatch --array=1-N}
k=${SLURM_ARRAY_TASK_ID}
# shellcheck disable=SC2086  # STUDY is a list of options
"$protean" "$command" "$WORLD" ${STUDY:-} --shard "$k/$shards" --out "$OUT/shard-$k" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" --quiet --no-report

# The report needs every shard complete; until then it says what is missing.
folders=()
for i in $(seq 1 "$shards"); do folders+=("$OUT/shard-$i"); done
if "$protean" "$command" --report "${folders[@]}" --out "$OUT" --quiet >"$OUT/report-$k.log" 2>&1; then
  echo "task $k wrote the report of all $shards shards into $OUT"
else
  echo "task $k: not every shard is done yet (the last task reports)"
fi
