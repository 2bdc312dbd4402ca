#!/usr/bin/env bash
# Runs every simulator scenario through `liosam run` and prints one table: accuracy against
# ground truth, speed and memory, and whether two runs gave identical trajectories.
#   bench/run_scenarios.sh [--duration S] [--scenarios "campus drive"] [--work DIR]
# Full-length scenarios by default (generation alone takes about real time per scenario).
# Not part of CI. Needs build/apps/liosam (bash scripts/build.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
liosam=build/apps/liosam
duration=0
scenarios="rotation walking campus park drive corridor"
work=bench_output
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration="$2"; shift 2 ;;
    --scenarios) scenarios="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --six-axis) extra+=(--six-axis); shift ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$liosam" ] || { echo "build first: bash scripts/build.sh" >&2; exit 2; }
mkdir -p "$work"
rows=()
for s in $scenarios; do
  sim="$work/$s-d$duration${extra[*]:+-6axis}"
  if [ ! -f "$sim/$s.bag" ]; then
    "$liosam" simulate --scenario "$s" --duration "$duration" "${extra[@]}" --out "$sim" >"$sim.simulate.log" 2>&1 \
      || { echo "simulate $s failed, see $sim.simulate.log" >&2; continue; }
  fi
  for run in run1 run2; do
    "$liosam" run --bag "$sim/$s.bag" --config "$sim/params.yaml" --out "$sim/$run" --quiet >"$sim/$run.log" 2>&1 \
      || { echo "run $s failed, see $sim/$run.log" >&2; continue 2; }
  done
  "$liosam" eval --gt "$sim/groundtruth.tum" --est "$sim/run1/trajectory.tum" --json "$sim/eval.json" \
    --svg "$sim/eval.svg" >/dev/null
  same=no
  cmp -s "$sim/run1/trajectory.tum" "$sim/run2/trajectory.tum" && same=yes
  rows+=("$(python3 - "$s" "$sim" "$same" <<'PY'
import json, sys
name, sim, same = sys.argv[1:4]
e = json.load(open(f"{sim}/eval.json"))
r = json.load(open(f"{sim}/run1/summary.json"))
t = r["ms_per_scan"]["total"]
def get(d, *keys):
    for k in keys:
        d = d[k]
    return d
print(f"| {name} | {get(e,'path_length_m'):.0f} | {get(e,'ate_translation_m','rmse'):.3f} | "
      f"{get(e,'end_to_end_m'):.3f} | {get(e,'drift_percent'):.3f} | {t['median']:.2f} | {t['p99']:.2f} | "
      f"{r['real_time_factor']:.1f} | {r['peak_rss_mib']:.0f} | {r['odometry']['reinitializations']} | {same} |")
PY
)")
done
echo
echo "| scenario | path m | ATE RMSE m | end-to-end m | drift % | median ms/scan | p99 ms/scan | real-time factor | peak RSS MiB | re-inits | deterministic |"
echo "|---|---|---|---|---|---|---|---|---|---|---|"
printf '%s\n' "${rows[@]}"
