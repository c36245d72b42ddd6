#!/usr/bin/env bash
# Regenerates every results page (docs/results/*.md) and every docs image from the
# commands that measure them, so that no figure in the docs can outlive the code.
#
#   tools/reproduce_docs.sh [--quick] [--build DIR] [--out DIR] [--work DIR] [--only PAGE,...] [--write-only]
#
#   (default)  the full measurements (about 45 minutes on 2 cores), written into this
#              repository's docs/results/ and docs/images/;
#   --quick    the same pages from a reduced set (few cases, seeds and laps; about 3
#              minutes), written into OUT/docs/ (default runs/docs-quick): the test suite
#              runs this; its figures are not the docs' figures;
#   --build    the build tree holding bin/protean (default build);
#   --out      where docs/results and docs/images are written (full: the repository);
#   --work     the commands' own folders (default runs/reproduce, or OUT/work with
#              --quick, emptied first); a full run's sweeps and strategies studies
#              found there resume;
#   --only     some pages: table1, engines, adversaries, strategies, team, mission, slip,
#              large_worlds, ros (it needs the ROS module and RViz), bench (table1's
#              runs are made first when engines or
#              adversaries need them);
#   --write-only  the pages again from the work folder's outputs, nothing run (after an
#              edit of a page's text; the commit, date and wall time stay the measured ones).
#
# Each page says which machine, commit and mode wrote it and how long its commands took.
# Every table on a page is a command's output (or picked from a command's CSV by
# tools/docs/results_tables.py); the prose between them says how to read them and
# carries no figure of its own. Exit status: 0 when every page was written.
set -euo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
quick=0 build=build out="" work="" only="" measuring=1
while [ $# -gt 0 ]; do
  case $1 in
    --quick) quick=1 ;;
    --build) build=$2; shift ;;
    --out) out=$2; shift ;;
    --work) work=$2; shift ;;
    --only) only=$2; shift ;;
    --write-only) measuring=0 ;;
    -h|--help) sed -n '2,24p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "reproduce_docs.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
  shift
done
cd "$repo"
protean=$(realpath -m "$build/bin/protean")
[ -x "$protean" ] || { echo "reproduce_docs.sh: no $protean: build first (bash tools/setup.sh protean)" >&2; exit 2; }
if [ $quick = 1 ]; then out=${out:-runs/docs-quick}; else out=${out:-.}; fi
work=${work:-$([ $quick = 1 ] && echo "$out/work" || echo runs/reproduce)}
# A reduced set never resumes: its folders start afresh.
[ $quick = 1 ] && [ $measuring = 1 ] && rm -rf "$work"
mkdir -p "$out/docs/results" "$out/docs/images" "$work"
out=$(realpath "$out"); work=$(realpath "$work")
results=$out/docs/results images=$out/docs/images
# Debian's interpreter (python3-yaml for the generated worlds), whatever python3 is first on PATH.
py=$([ -x /usr/bin/python3 ] && echo /usr/bin/python3 || command -v python3)
tables="$py $repo/tools/docs/results_tables.py"

all_pages="table1 engines adversaries strategies team mission slip large_worlds ros bench"
pages=${only//,/ }; pages=${pages:-$all_pages}
for p in $pages; do
  case " $all_pages " in *" $p "*) ;; *) echo "reproduce_docs.sh: no page '$p' (pages: $all_pages)" >&2; exit 2 ;; esac
done
wanted() { case " $pages " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }

commit=$(git -C "$repo" rev-parse --short HEAD 2>/dev/null || echo unknown)
[ -z "$(git -C "$repo" status --porcelain --untracked-files=no -- sim controllers render tools worlds 2>/dev/null)" ] || commit="$commit+ (uncommitted changes)"
cpu=$(lscpu 2>/dev/null | sed -n 's/^Model name: *//p' | head -1)
os=$(. /etc/os-release 2>/dev/null && echo "$PRETTY_NAME")
machine="$(nproc) cores (${cpu:-unknown CPU}), ${os:-unknown OS}"
mode=$([ $quick = 1 ] && echo "tools/reproduce_docs.sh --quick" || echo "tools/reproduce_docs.sh")

# say TEXT: progress on stderr, with the time since the start.
start_s=$SECONDS
say() { printf '[%4ds] %s\n' $((SECONDS - start_s)) "$*" >&2; }
# run CMD...: a command of a page, shown as the page shows it (build/bin/protean ...),
# its output kept in the work folder's log.
run() {
  [ $measuring = 1 ] || return 0
  say "$*"
  "$@" >>"$work/commands.log" 2>&1 || { echo "reproduce_docs.sh: failed: $*  (log: $work/commands.log)" >&2; exit 1; }
}
protean() { run "$protean" "$@"; }
# capture FILE CMD...: a command whose printout is the page's table, kept in FILE.
capture() {
  local file=$1; shift
  if [ $measuring = 1 ]; then
    say "$*"
    "$@" >"$file" 2>&1 || { echo "reproduce_docs.sh: failed: $* (log: $file)" >&2; exit 1; }
  fi
  [ -s "$file" ] || { echo "reproduce_docs.sh: no $file: measure first (without --write-only)" >&2; exit 1; }
}
# header PAGE TITLE: the page's first lines (who wrote it, where, when); footer: its
# commands' wall time. Both are kept in the work folder for --write-only.
header() {
  page=$1 page_start_s=$SECONDS
  [ $measuring = 0 ] || printf '%s\n%s\n%s\n%s\n' "$mode" "$commit" "$(date -u +%Y-%m-%d)" "$machine" >"$work/$page.written"
  [ -s "$work/$page.written" ] || { echo "reproduce_docs.sh: page $page was never measured in $work" >&2; exit 1; }
  mapfile -t meta <"$work/$page.written"
  printf '# %s\n\nWritten by `%s` at commit %s on %s, %s. Every table and image is\na command'"'"'s output, from the commands shown; the text says how to read them.\n\n' \
    "$2" "${meta[0]}" "${meta[1]}" "${meta[2]}" "${meta[3]}"
}
footer() {
  [ $measuring = 0 ] || echo $((SECONDS - page_start_s)) >"$work/$page.seconds"
  printf '\n---\nThis page'"'"'s commands took %s s of wall time.\n' "$(cat "$work/$page.seconds")"
}
# command_line ARGS: how a page shows a protean command.
show() { printf '    build/bin/protean %s\n\n' "$*"; }
image() { cp "$1" "$images/$2"; }

# ---------------------------------------------------------------------------------------
# Parameters: the full measurements and the reduced set.
if [ $quick = 1 ]; then
  t1_args=(--cases 1,8 --laps 1 --repeat 1)
  kin_args=(--engine kinematic --cases 1,8 --laps 2 --repeat 2)
  source_args=(--cases 1 --laps 2 --repeat 1 --engine kinematic); sources="keyed" source_cases=1
  sensitivity_args=(--laps 2 --seed-errors 1e-6)
  study_worlds="paper_empty paper_obstacles"
  study_args=(--strategies none,fto,additional_waypoints --intensities 1 --repeat 2 --laps 2)
  spot_args=(--engine bullet --repeat 1 --laps 2)
  spot_points_paper_empty=fto:1 spot_points_paper_obstacles=fto:1
  keyed_args=(--strategies none,fto --intensities 1 --repeat 1 --laps 2)
  traps="u_facing closed_ring u_on_contour"; trap_cases="1 8"
  patrol_n=2 patrol_seed=15000
  slip_frictions="[0.8, 0.05]" slip_seeds=1 slip_laps=1
  scaling_args=(--duration 5 --repeat 1)
  bench_args=(--duration 2 --repeat 1 --world worlds/paper_empty.yaml); bench_what=pipeline,sensor,render
  team_args=(--sizes 1,2 --strategies cyclic,spacing,agmon --repeat 1 --laps 1 --intruder-s 30)
  team_spot_args=(--engine bullet --sizes 2 --strategies cyclic,agmon --repeat 1 --laps 1 --intruder-s 30)
  agmon_checks="2:8:1:60:1" agmon_laps=2
else
  t1_args=(--repeat 5)
  kin_args=(--engine kinematic --repeat 20)
  source_args=(--cases 1,8 --repeat 5); sources="cat_map_lattice mt19937 keyed"
  sensitivity_args=()
  study_worlds="paper_empty paper_obstacles"
  study_args=()
  spot_args=(--engine bullet --repeat 4)
  # The points of each world's kinematic fronts when this list was drawn up, and none.
  spot_points_paper_empty=additional_waypoints:0.5,additional_waypoints:2,fto:1,fto:2,fto:0.25,fto:0.5,fto:1.5,additional_waypoints:1,additional_waypoints:1.5,random_turnback:0.25
  spot_points_paper_obstacles=additional_waypoints:2,fto:1.5,fto:2,fto:0.25,fto:0.5,fto:1,additional_waypoints:0.5,additional_waypoints:1,additional_waypoints:1.5,random_turnback:0.25
  keyed_args=(--strategies none,fto)
  traps=$(cd worlds/traps && ls *.yaml | sed 's/\.yaml$//' | tr '\n' ' '); trap_cases="1 2 3 4 5 6 7 8"
  patrol_n=200 patrol_seed=15000
  slip_frictions="" slip_seeds="" slip_laps=""
  scaling_args=(--duration 200 --repeat 3)
  bench_args=(--repeat 7); bench_what=pipeline,sensor,memory,render,scaling,table1,study,team
  team_args=()
  team_spot_args=(--engine bullet --sizes 3,4 --repeat 4 --laps 5 --intruder-s 30)
  # N:d:tau:T:seed of the agmon teams measured against the abstract model.
  agmon_checks="2:8:1:60:1 3:10:1:32:3 4:8:1:30:4 6:6:1:17.8:6 6:6:2:17.8:7" agmon_laps=20
fi
worlds="paper_empty paper_obstacles"

# ---------------------------------------------------------------------------------------
table1_runs() {
  [ "${made_table1:-}" = 1 ] && return
  for w in $worlds; do
    protean table1 --world "worlds/$w.yaml" "${t1_args[@]}" --out "$work/table1-$w" --quiet
  done
  made_table1=1
}

page_table1() {
  {
    header table1 "The paper's Table 1, reproduced"
    table1_runs
    cat <<'EOF'
The paper's eight cases (Curiac & Volosencu 2015, Table 1: ranges of the time between
FTOs t_s and of their lifetime t_a), 40 laps a run, the cat map seeded at (0.18, 0.35)
and shifted seeds for the repeats, TangentBug, on the Bullet engine in the paper's
12 m x 12 m workspace; the first row is the same patrol without FTOs. Each column is
defined in [../metrics.md](../metrics.md); `table1.md` says how many runs, simulated
seconds and physics steps the command ran and its wall time.

How to read it against the paper: RMSD at P is the spread of the laps' crossings of the
cross-section at P(4, 1) (eq. 8); the paper reports it between about half a metre and a
metre, growing with t_a,max and as t_s,max shrinks. MTBFTO eq. 6 is the paper's formula,
"expected" the true mean of the drawn intervals, "measured" what the run saw. The
columns after the paper's are ours: what the FTOs cost the mission (lap time, path, the
worst lap, the longest time without progress) and what they buy against a short-window
sniper (prediction errors, firing solution, straight runs). The stronger adversaries'
sections are explained in [adversaries.md](adversaries.md).

EOF
    for w in $worlds; do
      printf '## %s\n\n' "$w"
      show "table1 --world worlds/$w.yaml ${t1_args[*]}"
      $tables demote "$work/table1-$w/table1.md" | sed '1d'
    done
    cat <<'EOF'
The first three laps of `paper_empty` without FTOs, in case 1 and in case 8 (the paper's
figures 7, 8 and 10), and RMSD at P against MTBFTO over the cases:

| FTO-free | case 1 | case 8 |
|---|---|---|
| ![FTO-free](../images/baseline.png) | ![case 1](../images/case1.png) | ![case 8](../images/case8.png) |

![RMSD at P against MTBFTO](../images/rmsd_vs_mtbfto.png)
EOF
    footer
  } >"$results/table1.md"
  image "$work/table1-paper_empty/baseline.png" baseline.png
  for c in 1 8; do  # the first seed's run: caseN.png alone, caseN-r1.png among repeats
    local first=$work/table1-paper_empty/case$c-r1.png
    [ -f "$first" ] || first=$work/table1-paper_empty/case$c.png
    image "$first" "case$c.png"
  done
  image "$work/table1-paper_empty/rmsd_vs_mtbfto.png" rmsd_vs_mtbfto.png
}

page_engines() {
  table1_runs
  {
    header engines "Bullet and the kinematic engine side by side"
    cat <<'EOF'
The same cases on the paper's idealised robot (`physics.engine: kinematic`: a unicycle
that does exactly what its limited command asks, rays against the obstacles' outlines;
[../physics.md](../physics.md), "Engines"), beside the Bullet runs of
[table1.md](table1.md). Each cell is "Bullet / kinematic", mean ± standard deviation
over each engine's seeds (the kinematic engine's first seeds are Bullet's).

Both robots share body, clearance, sensor and command limits, so what differs is what
Bullet adds: motor dynamics, mass and inertia on real wheels, and slip. Where the two
agree within the seed spread, many-seed studies can run on the kinematic engine; slip,
which it cannot have, is where they part ([slip.md](slip.md)).

EOF
    for w in $worlds; do
      protean table1 --world "worlds/$w.yaml" "${kin_args[@]}" --out "$work/kinematic-$w" --quiet
      printf '## %s\n\n' "$w"
      show "table1 --world worlds/$w.yaml ${kin_args[*]}"
      sed -n '3p' "$work/kinematic-$w/table1.md"; echo
      $tables side-by-side --cols "RMSD at P (m)=rmsd_m:3+std,lap time +%=lap_time_overhead_pct:1+std,firing solution CV=firing_fraction_cv:3+std,straight run median (s)=straight_median_s:1+std,speed during FTOs / cruise=fto_speed_ratio_median:2+std,sideways dodge (m)=fto_dodge_median_m:3+std,worst lap +%=worst_lap_overhead_pct:1,runs completed=completed:0,collisions=collisions:0" \
        "$work/table1-$w/table1.csv" "$work/kinematic-$w/table1.csv"
      echo
    done
    footer
  } >"$results/engines.md"
}

page_adversaries() {
  table1_runs
  {
    header adversaries "The adversaries, on Table 1"
    cat <<'EOF'
Four adversaries besides the short-window sniper, each defined in
[../metrics.md](../metrics.md) exactly enough to recompute: tracking-filter snipers
(Kalman CV and CA, an EKF coordinated turn, an IMM, each also self-tuned), an ambusher
who learns from earlier laps where the robot passes (scored on laps it has seen and on
laps it has not), the patrol's schedule (idleness, visit-order entropy), and an
adversary who knows the method but not the seed (it reads FTOs from the trajectory as
dodges and fits the cat map to the last k it saw). Their tables for the Table 1 runs are
in [table1.md](table1.md); here is the threat report over those runs, the same
adversaries for every FTO source, and the seed sensitivity of the cat map.

How to read it: a tracking filter that fires more often than the sniper, or an
ambusher whose out-of-sample hits stay high, gets what the zig-zag was meant to hide.
The method-aware adversary's "next FTO" errors are to be read against the blind guess
(the mean interval): well below it, the source gives its next FTO away.

EOF
    for w in $worlds; do
      protean threat "$work/table1-$w" --quiet
      printf '## The threat report, %s\n\n' "$w"
      show "threat DIR   # DIR: the table1 folder of table1.md"
      $tables demote "$work/table1-$w/threat.md" | sed '1d'
      echo
      printf '![threat report, %s](../images/threat_%s.png)\n\n' "$w" "$w"
      image "$work/table1-$w/threat.png" "threat_$w.png"
    done
    printf '## Which source\n\n'
    cat <<'EOF'
The same adversaries on `paper_empty` for each FTO source (`fto.source`). The sniper's
and the ambusher's columns only see the timing distribution, which every source shares;
the method-aware adversary assumes the cat map, so against the others it should do no
better than blind.

EOF
    local csvs=("cat_map=$work/table1-paper_empty/table1.csv")
    for s in $sources; do
      protean table1 --source "$s" "${source_args[@]}" --out "$work/source-$s" --quiet
      show "table1 --source $s ${source_args[*]}"
      csvs+=("$s=$work/source-$s/table1.csv")
    done
    $tables columns --cases "${source_cases:-1,8}" --cols "lap time +%=lap_time_overhead_pct:1,Kalman CV firing=firing_fraction_kalman_cv:3,ambusher out-of-sample weakest=ambush_hit_weakest_out_of_sample:3,median=ambush_hit_median_out_of_sample:3,next FTO from dodges k = 5 (s)=aware_next_error_median_s_k5:2,from the record k = 5 (s)=recorded_next_error_median_s_k5:2,blind (s)=blind_next_error_median_s:2" "${csvs[@]}"
    printf '\n## Seed sensitivity\n\n'
    protean sensitivity worlds/paper_empty.yaml "${sensitivity_args[@]}" --out "$work/sensitivity" --quiet
    show "sensitivity worlds/paper_empty.yaml ${sensitivity_args[*]}"
    $tables demote "$work/sensitivity/sensitivity.md" | sed '1d'
    footer
  } >"$results/adversaries.md"
}

page_strategies() {
  {
    header strategies "Strategies side by side"
    cat <<'EOF'
Every strategy of `strategy.name` ([../controllers.md](../controllers.md), "Strategies")
at every intensity on the paper's worlds, the mission and the avoider unchanged:
`protean strategies` runs them as one sweep and writes strategies.md (every point with
the adversaries' success and its lap-time overhead against `none`, each adversary's
Pareto front marked, and the least success within a 10 % and a 25 % overhead),
strategies.csv and pareto.png. The columns are defined in
[../metrics.md](../metrics.md), "The strategies study". Only `fto` has a method-aware
adversary; its front holds `fto` points only.

How to read it: a strategy earns its cost where it is on an adversary's front; the
budget tables name, for each adversary, the point to pick at each cost.

EOF
    for w in $study_worlds; do
      protean strategies "worlds/$w.yaml" "${study_args[@]}" --out "$work/strategies-$w" --quiet
      printf '## %s, kinematic\n\n' "$w"
      show "strategies worlds/$w.yaml ${study_args[*]}"
      $tables demote "$work/strategies-$w/strategies.md" | sed '1d'
      printf '\n![the fronts, %s](../images/strategies_pareto_%s.png)\n\n' "$w" "$w"
      image "$work/strategies-$w/pareto.png" "strategies_pareto_$w.png"
    done
    printf '## Bullet spot-checks\n\nThe fronts'"'"' points again on the Bullet engine, fewer seeds: do the same strategies win?\n\n'
    for w in $study_worlds; do
      local points_var=spot_points_$w
      protean strategies "worlds/$w.yaml" "${spot_args[@]}" --points "${!points_var}" --out "$work/bullet-$w" --quiet
      printf '### %s\n\n' "$w"
      show "strategies worlds/$w.yaml ${spot_args[*]} --points ${!points_var}"
      $tables demote "$work/bullet-$w/strategies.md" | $tables demote /dev/stdin | sed '1d'
    done
    printf '## FTOs from a seeded PRNG or the keyed stream\n\n'
    for s in keyed mt19937; do
      protean strategies worlds/paper_empty.yaml "${keyed_args[@]}" --set "fto.source=$s" --out "$work/strategies-$s" --quiet
      printf '### fto.source: %s\n\n' "$s"
      show "strategies worlds/paper_empty.yaml ${keyed_args[*]} --set fto.source=$s"
      $tables demote "$work/strategies-$s/strategies.md" | $tables demote /dev/stdin | sed '1d'
    done
    footer
  } >"$results/strategies.md"
}

page_team() {
  {
    header team "Teams: the FTO method against Agmon's optimal patrol"
    cat <<'EOF'
A team of robots on the paper's square (`worlds/team_paper.yaml`, kinematic), each
robot with its own FTO stream when FTOs are on. The team strategies are in
[../controllers.md](../controllers.md), "Teams"; the figures in
[../metrics.md](../metrics.md), "The team study" and "Against Agmon's model".

## The anchor: an agmon team against the abstract model

An `agmon` team at p*, FTO-free, measured in the abstract model's own terms (each
robot's place on the model's grid, the intruder's segment i ahead of it, detection at
the model's steps) beside the model's PPD_i for the same d, t, tau and p: the `agmon`
block of `team.json`'s metrics (`protean perimeter DIR` prints the same comparison from
trajectory.csv when the run keeps one).

EOF
    for check in $agmon_checks; do
      IFS=: read -r n d tau t seed <<<"$check"
      local dir="$work/agmon-$n-$d-$tau"
      # No trajectory.csv (20 rows a second of every robot: gigabytes for these runs);
      # team.json holds the same comparison from centres sampled at 10 Hz.
      protean run worlds/team_paper.yaml --set team.size="$n" --set team.strategy=agmon --set team.agmon_segments="$d" \
        --set team.agmon_turn_steps="$tau" --set team.agmon_intruder_s="$t" --set seed="$seed" --set fto.enabled=false \
        --laps "$agmon_laps" --out "$dir" --overwrite --quiet --no-render --no-trajectory
      printf '### %s robots, d = %s, tau = %s, T = %s s\n\n' "$n" "$d" "$tau" "$t"
      show "run worlds/team_paper.yaml --set team.size=$n --set team.strategy=agmon --set team.agmon_segments=$d --set team.agmon_turn_steps=$tau --set team.agmon_intruder_s=$t --set seed=$seed --set fto.enabled=false --laps $agmon_laps --out DIR"
      $tables agmon "$dir/team.json"
      printf '\n'
    done
    cat <<'EOF'
## The study

Every team size and team strategy with and without FTOs (`protean team`). How to read
it: the first table is the finding. For each team size, intruder time and intruder, does
the best FTO team reach the detection of the agmon team at p*, and at what lap-time cost
(against the cyclic FTO-free team of the same size)? PPD is the weakest 0.5 m section's.

EOF
    protean team worlds/team_paper.yaml "${team_args[@]}" --out "$work/team" --quiet
    show "team worlds/team_paper.yaml ${team_args[*]}"
    $tables demote "$work/team/team.md" | sed '1d' | sed 's#](team.png)#](../images/team.png)#'
    image "$work/team/team.png" team.png
    cat <<'EOF'

## Bullet spot-check

The same study on the Bullet engine (wheel torques, friction, the other robots as boxes
in each robot's world), fewer sizes, seeds and laps: does the finding hold with physics?

EOF
    protean team worlds/team_paper.yaml "${team_spot_args[@]}" --out "$work/team-bullet" --quiet
    show "team worlds/team_paper.yaml ${team_spot_args[*]}"
    $tables demote "$work/team-bullet/team.md" | $tables demote /dev/stdin | sed '1d' |
      sed 's#](team.png)#](../images/team_bullet.png)#'
    image "$work/team-bullet/team.png" team_bullet.png
    footer
  } >"$results/team.md"
}

page_mission() {
  {
    header mission "The mission in worlds it was not tuned on"
    cat <<'EOF'
The paper's second promise is that the mission is never compromised: every reachable
waypoint reached, every lap done, nothing touched, the footprint inside the declared
workspace ([../controllers.md](../controllers.md), "The mission comes first", states the
rules that make it so). Three measurements, from the easiest to the hardest.

## The trap worlds, every avoider

`worlds/traps/` holds worlds that defeat local avoiders (a U facing the robot, a long
wall, a door off the line, nested U's, a spiral, a zig-zag corridor, a robot shut in a
ring, ...). A complete avoider (TangentBug) reaches every goal it can reach and ends
`unreachable` where it cannot (`closed_ring`, `robot_in_ring`); Bug0 and Bug2 are there
for comparison. Each cell: how the run ended, simulated time, path driven.

EOF
    local files=""; for t in $traps; do files="$files worlds/traps/$t.yaml"; done
    # shellcheck disable=SC2086
    protean compare $files --out "$work/traps" --quiet
    show "compare$files"
    sed '1,2d' "$work/traps/compare.md"
    cat <<'EOF'

| U facing the robot | closed ring |
|---|---|
| ![](../images/trap_u_facing.png) | ![](../images/trap_closed_ring.png) |

## The trap worlds with FTOs, in every Table 1 timing

TangentBug with FTOs on, in each of the paper's timings: how each run ended.

EOF
    image "$work/traps/u_facing/tangent_bug/trajectory.png" trap_u_facing.png
    image "$work/traps/closed_ring/tangent_bug/trajectory.png" trap_closed_ring.png
    local timings=("2, 20|0.3, 2.5" "0, 15|0.3, 2.5" "0, 10|0.3, 2.5" "0, 7|0.3, 2.5"
                   "2, 20|0.3, 5" "0, 15|0.3, 5" "0, 10|0.3, 5" "0, 7|0.3, 5")
    local csvs=()
    for c in $trap_cases; do
      local t_s=${timings[$((c - 1))]%|*} t_a=${timings[$((c - 1))]#*|}
      # shellcheck disable=SC2086
      protean compare $files --avoiders tangent_bug --set fto.enabled=true --set "fto.t_s_range_s=[$t_s]" \
        --set "fto.t_a_range_s=[$t_a]" --out "$work/traps-case$c" --quiet
      csvs+=("case $c=$work/traps-case$c/compare.csv")
    done
    show "compare$files --avoiders tangent_bug --set fto.enabled=true --set \"fto.t_s_range_s=[T_S]\" --set \"fto.t_a_range_s=[T_A]\"   # each case's ranges"
    $tables outcomes "${csvs[@]}"
    cat <<EOF

## Generated patrol worlds

\`tools/traps/patrol_check.sh N SEED OUT\` generates N seeded patrol worlds (workspaces
8-16 m a side, some walled; rectangular or polygonal contours; pillars, U's and L's on,
beside and outside the contour, docks on the border, corridors, and solid blocks with
the patrol a corridor round them), runs each once without FTOs (a world is feasible
when that run completes) and in all eight Table-1 timings with FTOs, 2 laps each. It
exits 1 when a run of a feasible world misses its laps, collides, leaves its workspace
or ends stuck. Its report:

    tools/traps/patrol_check.sh $patrol_n $patrol_seed OUT

EOF
    run bash tools/traps/patrol_check.sh "$patrol_n" "$patrol_seed" "$work/patrol" "$protean"
    sed 's/^/    /' "$work/patrol/check.txt"
    footer
  } >"$results/mission.md"
}

page_slip() {
  local sweeps=$work/sweeps; mkdir -p "$sweeps"
  local slip=worlds/sweeps/slip.yaml reference=worlds/sweeps/slip_reference.yaml icy=worlds/sweeps/icy_patches.yaml
  if [ $quick = 1 ]; then  # the same sweeps, reduced: two floors, one seed, one lap
    for f in slip slip_reference icy_patches; do
      sed -e "s#^scenario: \.\./#scenario: $repo/worlds/#" -e "s/^seeds: .*/seeds: $slip_seeds/" \
          -e "s/mission.laps: [0-9]*/mission.laps: $slip_laps/" \
          -e "s/^\(  ground.friction: \).*/\1$slip_frictions/" -e "s/^\(  ground.patches.0.friction: \).*/\1$slip_frictions/" \
          "worlds/sweeps/$f.yaml" >"$sweeps/$f.yaml"
    done
    slip=$sweeps/slip.yaml reference=$sweeps/slip_reference.yaml icy=$sweeps/icy_patches.yaml
  fi
  local columns=metrics.slip_mean,metrics.slip_p95,metrics.slip_above_threshold_fraction,metrics.tracking_error_mean_m,metrics.rmsd_m,metrics.fto_dodge_median_m,metrics.firing_fraction_cv,metrics.mean_lap_s,metrics.straight_median_s,collisions,laps_completed
  {
    header slip "Wheel slip and the zig-zag"
    cat <<'EOF'
How floor friction changes the zig-zags FTOs ask for: `paper_empty` (case 1) on floors
from dry to ice, with FTOs and without, on the Bullet engine; the same runs on the
kinematic engine (no slip) as the reference; and ice patches across the contour.
`sweep_means.md` holds the mean and spread over the seeds of each setting. Slip is the
|slip ratio| of the wheels on the ground at every physics step (mean, 95th percentile,
share of steps above 0.2); the tracking error is the commanded (v, omega) integrated
from the real pose against the real pose after 1 s windows; the dodge is the median
sideways displacement per FTO. Every column is in [../metrics.md](../metrics.md).

How to read it: where the slip columns stay at the dry floor's values the floor changes
nothing; the zig-zag is gone when the dodge and RMSD at P fall to the FTO-free values
while the laps are still done; the mission is lost when laps_completed falls.

## Uniform friction

EOF
    protean sweep "$slip" --out "$work/slip" --plot metrics.rmsd_m,metrics.slip_mean --table "$columns" --quiet
    show "sweep worlds/sweeps/slip.yaml --plot metrics.rmsd_m,metrics.slip_mean --table $columns"
    cat "$work/slip/sweep_means.md"; echo
    printf '\n![RMSD at P against friction](../images/slip_rmsd_vs_friction.png) ![slip against friction](../images/slip_mean_vs_friction.png)\n\n'
    printf '## The no-slip reference\n\n'
    protean sweep "$reference" --out "$work/slip-reference" --table "$columns" --quiet
    show "sweep worlds/sweeps/slip_reference.yaml --table $columns"
    cat "$work/slip-reference/sweep_means.md"; echo
    printf '\n## Icy patches\n\n`worlds/slip_icy_patches.yaml`: ice across the left edge of the contour (its friction swept), ice across the top edge and a wet corner, the rest dry.\n\n'
    protean sweep "$icy" --out "$work/icy" --plot metrics.rmsd_m --table "$columns" --quiet
    show "sweep worlds/sweeps/icy_patches.yaml --plot metrics.rmsd_m --table $columns"
    cat "$work/icy/sweep_means.md"; echo
    printf '\n![RMSD at P against the patch'"'"'s friction](../images/icy_rmsd_vs_friction.png)\n'
    footer
  } >"$results/slip.md"
  image "$work/slip/plot-metrics_rmsd_m-vs-ground_friction.png" slip_rmsd_vs_friction.png
  image "$work/slip/plot-metrics_slip_mean-vs-ground_friction.png" slip_mean_vs_friction.png
  image "$work/icy/plot-metrics_rmsd_m-vs-ground_patches_0_friction.png" icy_rmsd_vs_friction.png
}

page_large_worlds() {
  {
    header large_worlds "Large worlds"
    cat <<'EOF'
What static obstacles cost away from the robot, and what a large mesh costs. The bench
scatters N boxes at seeded positions at least 2 m off the patrol contour, and compares
with the same world with the obstacles in Bullet's object list,
as Bullet's examples build worlds. Then a building beside the contour as one box or as a
generated OBJ mesh of about a hundred thousand triangles: load time and ray cost.

How to read it: "vs empty" near 1 means obstacles off the path cost nothing, provided
the bench found every run on the empty world's path (it says so: a wide dodge can bring a
box into the sensor's range, and then the runs differ in more than the boxes); the
mesh's ray cost against the box's says whether the mesh's BVH does its work
([../physics.md](../physics.md), "Large worlds").

EOF
    show "bench --what scaling-world ${scaling_args[*]}"
    capture "$work/scaling-world.txt" "$protean" bench --what scaling-world "${scaling_args[@]}"
    sed 's/^/    /' "$work/scaling-world.txt"
    footer
  } >"$results/large_worlds.md"
}

page_ros() {
  local ros=$work/ros
  if [ $measuring = 1 ]; then
    [ -f "$(dirname "$protean")/../lib/libprotean_ros_commands.so" ] ||
      { echo "reproduce_docs.sh: page ros needs protean's ROS module (bash tools/setup.sh builds it; or leave the page out with --only)" >&2; exit 1; }
    rm -rf "$ros"; mkdir -p "$ros"
  fi
  {
    header ros "ROS: a run as a bag, in RViz, and driven by a ROS node"
    cat <<'EOF'
What [../ros.md](../ros.md) describes, made: a run of `paper_empty` (1 lap, Bullet)
exported as a bag, the bag as `rosbag info` reads it, RViz 1.14 showing it under Xvfb
(`tools/ros/rviz_screenshots.sh`), and the same lap driven by a ROS node instead of
TangentBug (`protean ros` with `tools/ros/examples/lap_controller.py`, a rosmaster of the
page's own on a free port).

EOF
    show "run worlds/paper_empty.yaml --laps 1 --out RUN"
    protean run worlds/paper_empty.yaml --laps 1 --quiet --set metrics.compare_with_fto_free=false --out "$ros/run"
    show "export RUN --bag run.bag"
    protean export "$ros/run" --bag "$ros/run.bag"
    printf '    rosbag info run.bag\n\n'
    capture "$work/ros_info.txt" rosbag info "$ros/run.bag"
    sed -e "s#$ros/##" -e 's/^/    /' "$work/ros_info.txt"
    cat <<'EOF'

How to read it: one message per scan on `/scan`, per control tick on `/scan_fto` and
`/cmd_vel`, per trajectory row on `/odom`, `/joint_states` and `/tf` (and the start on
`/tf`), one on each latched topic, and two on `/protean/ftos` for each FTO (its
appearance and its end) after an empty first one.

The lap from above once the bag has played (the odometry trail in blue, the
cross-section in magenta), and close by as the first FTO appears: the avoider's scan in
purple lies on the FTO (orange), which the real scan (grey) does not see.

| the lap | the first FTO |
|---|---|
| ![the lap in RViz](../images/rviz_lap.png) | ![the first FTO in RViz](../images/rviz_fto.png) |

EOF
    if [ $measuring = 1 ]; then
      say "tools/ros/rviz_screenshots.sh"
      bash "$repo/tools/ros/rviz_screenshots.sh" "$ros/run" "$ros/run.bag" "$ros" >>"$work/commands.log" 2>&1 ||
        { echo "reproduce_docs.sh: failed: tools/ros/rviz_screenshots.sh (log: $work/commands.log)" >&2; exit 1; }
    fi
    image "$ros/rviz_lap.png" rviz_lap.png
    image "$ros/rviz_fto.png" rviz_fto.png
    printf '## The lap driven over ROS\n\n'
    printf '    roscore &\n    /usr/bin/python3 tools/ros/examples/lap_controller.py &\n'
    show "ros worlds/paper_empty.yaml --laps 1 --out ROSRUN"
    if [ $measuring = 1 ]; then
      say "protean ros worlds/paper_empty.yaml, driven by lap_controller.py"
      local port; port=$($py -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
      (
        export ROS_MASTER_URI=http://127.0.0.1:$port ROS_HOME=$ros ROS_LOG_DIR=$ros ROS_IP=127.0.0.1
        rosmaster --core -p "$port" >"$ros/master.log" 2>&1 &
        master=$!
        for _ in $(seq 100); do rosparam list >/dev/null 2>&1 && break; sleep 0.1; done
        /usr/bin/python3 "$repo/tools/ros/examples/lap_controller.py" >"$ros/controller.log" 2>&1 &
        controller=$!
        status=0
        "$protean" ros worlds/paper_empty.yaml --laps 1 --quiet --no-render --out "$ros/rosrun" >>"$work/commands.log" 2>&1 || status=$?
        kill $controller $master; wait 2>/dev/null || true  # (a background job ignores SIGINT)
        exit $status
      ) || { echo "reproduce_docs.sh: failed: protean ros (logs in $ros)" >&2; exit 1; }
      $py - "$ros/run/summary.json" "$ros/rosrun/summary.json" >"$work/ros_laps.md" <<'PY'
import json, sys
rows = [("TangentBug, in protean", sys.argv[1]), ("lap_controller.py, over ROS", sys.argv[2])]
print("| avoider | status | lap (s) | FTOs | collisions | RMSD at P (m) | firing fraction (CV sniper) |")
print("|---|---|---|---|---|---|---|")
for name, path in rows:
    s = json.load(open(path)); m = s["metrics"]
    print(f"| {name} | {s['status']} | {m['mean_lap_s']:.1f} | {s['ftos']} | {s['collisions']} | "
          f"{m['rmsd_m']:.3f} | {m['firing_fraction_cv']:.3f} |")
PY
    fi
    cat "$work/ros_laps.md"
    cat <<'EOF'

How to read it: the same lap and the same FTO times (the cat map's), two avoiders. The
ROS node dodges by a rule of its own (it creeps and turns toward the freer side), so its
path and the adversaries' figures are its own; status `completed` with 0 collisions is
the mission kept.
EOF
    footer
  } >"$results/ros.md"
}

page_bench() {
  {
    header bench "Performance"
    cat <<'EOF'
What `protean bench` measures, as it printed it: the whole pipeline against bare Bullet
stepping the same world with the run's own wheel torques (it retraces the run's path
exactly), the robot model against the same robot built from plain Bullet rigid bodies,
where each physics step's time goes, the range sensor's rays per second, peak memory,
images and 3D frames, table1's wall time, the throughput of parallel runs, and what a
team of 6 costs against one robot (the same laps; a team that slows its robots simulates
more robot-seconds, printed beside it). The machine is shared: compare figures measured together (the bench interleaves the runs it
compares and prints medians).

EOF
    show "bench --what $bench_what ${bench_args[*]}"
    capture "$work/bench.txt" "$protean" bench --what "$bench_what" "${bench_args[@]}"
    sed 's/^/    /' "$work/bench.txt"
    footer
  } >"$results/bench.md"
}

for p in $all_pages; do
  if wanted "$p"; then say "page $p"; "page_$p"; fi
done

# Every page written, with a table or a report, and every image it links.
missing=0
for p in $pages; do
  f=$results/$p.md
  if ! grep -q '^|---\|^    ' "$f" 2>/dev/null; then echo "reproduce_docs.sh: $f has no table" >&2; missing=1; fi
  for img in $(grep -o '(\.\./images/[^)]*)' "$f" | tr -d '()' | sed 's#\.\./images/##'); do
    [ -s "$images/$img" ] || { echo "reproduce_docs.sh: $f links a missing image $img" >&2; missing=1; }
  done
done
[ $missing = 0 ] || exit 1
say "done: $(echo $pages | wc -w) pages in $results"
