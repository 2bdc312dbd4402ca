#!/usr/bin/env bash
# Runs every simulator scenario through `liosam run` in the paper's three configurations
# (Table II) and prints one table: accuracy against ground truth, loop and GPS factors (loops
# checked against ground truth: wrong = off by > 0.5 m or 2 deg), speed, memory, and whether
# two runs gave identical trajectories.
#   bench/run_scenarios.sh [--duration S] [--scenarios "campus drive"] [--modes "odom gps sam"]
#                          [--work DIR] [--six-axis] [--bags DIR]
# Modes: odom = LIO-odom (GPS and loops off), gps = LIO-GPS (GPS only), sam = LIO-SAM (both).
# Full-length scenarios by default (generation alone takes about real time per scenario);
# --bags DIR reuses DIR/<scenario>/<scenario>.bag (+ groundtruth.tum, params.yaml) when there.
# The determinism check re-runs the first mode only. Not part of CI. Needs build/apps/liosam.
set -euo pipefail
cd "$(dirname "$0")/.."
liosam=build/apps/liosam
duration=0
scenarios="rotation walking campus park drive corridor"
modes="odom gps sam"
work=bench_output
bags=""
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration="$2"; shift 2 ;;
    --scenarios) scenarios="$2"; shift 2 ;;
    --modes) modes="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --bags) bags="$2"; shift 2 ;;
    --six-axis) extra+=(--six-axis); shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$liosam" ] || { echo "build first: bash scripts/build.sh" >&2; exit 2; }
mkdir -p "$work"

# mode_config MODE PARAMS OUT: the scenario's params.yaml with the mode's switches.
mode_config() {
  local gps=false loops=false
  case "$1" in
    odom) ;;
    gps) gps=true ;;
    sam) gps=true; loops=true ;;
    *) echo "unknown mode $1 (odom, gps, sam)" >&2; exit 2 ;;
  esac
  { cat "$2"; printf '  gpsEnableFlag: %s\n  loopClosureEnableFlag: %s\n' "$gps" "$loops"; } > "$3"
}

rows=()
for s in $scenarios; do
  sim="$work/$s-d$duration${extra[*]:+-6axis}"
  if [ -n "$bags" ] && [ -f "$bags/$s/$s.bag" ] && [ "$duration" = 0 ] && [ ${#extra[@]} -eq 0 ]; then
    sim="$bags/$s"
  elif [ ! -f "$sim/$s.bag" ]; then
    "$liosam" simulate --scenario "$s" --duration "$duration" "${extra[@]}" --out "$sim" >"$sim.simulate.log" 2>&1 \
      || { echo "simulate $s failed, see $sim.simulate.log" >&2; continue; }
  fi
  first=1
  for mode in $modes; do
    out="$work/$s-d$duration${extra[*]:+-6axis}-$mode"
    mkdir -p "$out"
    mode_config "$mode" "$sim/params.yaml" "$out/params.yaml"
    runs="run1"
    [ $first = 1 ] && runs="run1 run2"
    for run in $runs; do
      "$liosam" run --bag "$sim/$s.bag" --config "$out/params.yaml" --out "$out/$run" --quiet >"$out/$run.log" 2>&1 \
        || { echo "run $s $mode failed, see $out/$run.log" >&2; continue 2; }
    done
    "$liosam" eval --gt "$sim/groundtruth.tum" --est "$out/run1/trajectory.tum" --json "$out/eval.json" \
      --svg "$out/eval.svg" --graph "$out/run1/graph.g2o" --keyframes "$out/run1/keyframes.tum" >/dev/null
    same=-
    if [ $first = 1 ]; then
      same=no
      cmp -s "$out/run1/trajectory.tum" "$out/run2/trajectory.tum" && same=yes
    fi
    first=0
    rows+=("$(python3 - "$s" "$mode" "$out" "$same" <<'PY'
import json, sys
name, mode, out, same = sys.argv[1:5]
e = json.load(open(f"{out}/eval.json"))
r = json.load(open(f"{out}/run1/summary.json"))
t = r["ms_per_scan"]["total"]
g = r.get("graph", {})
loops = f"{g['loops']['added']} / {e['loops']['wrong']}" if g else "-"
gps = str(g["gps"]["added"]) if g else "-"
print(f"| {name} | {mode} | {e['path_length_m']:.0f} | {e['ate_translation_m']['rmse']:.3f} | "
      f"{e['end_to_end_m']:.3f} | {e['drift_percent']:.3f} | {loops} | {gps} | {t['median']:.2f} | "
      f"{t['p99']:.2f} | {r['real_time_factor']:.1f} | {r['peak_rss_mib']:.0f} | "
      f"{r['odometry']['reinitializations']} | {same} |")
PY
)")
  done
done
echo
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
echo "| scenario | mode | path m | ATE RMSE m | end-to-end m | drift % | loops added / wrong | GPS factors | median ms/scan | p99 ms/scan | real-time factor | peak RSS MiB | re-inits | deterministic |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
