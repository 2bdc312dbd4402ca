#!/usr/bin/env bash
# Memory of `liosam run` over a long simulated drive: samples the process's VmRSS every few
# seconds and prints RSS and keyframe count every 10 minutes of bag time, RSS growth per hour,
# and how much of the growth the keyframes explain (least-squares RSS vs keyframes).
#   bench/memory_drive.sh [--minutes 60] [--interval 2] [--work DIR] [--config mode] [--sim DIR]
# The simulated drive is one 3-minute figure-eight-and-loop that starts and ends standing
# still at the same pose (the simulator does not make it longer: --duration only shortens,
# --scale only shrinks); bench/repeat_bag.py plays it back to back, stamps shifted, as one
# recording of --minutes (repeated laps of the same streets, as a delivery round would).
# --config: sam (GPS + loops, default), odom (both off). --sim DIR reuses a simulated drive
# (DIR/drive.bag, groundtruth.tum, params.yaml) instead of simulating one into WORK/sim.
# Not part of CI; needs build/apps/liosam and python3-rosbag; the long bag takes ~250 MB per
# minute of bag time in WORK.
set -euo pipefail
cd "$(dirname "$0")/.."
liosam=${LIOSAM:-build/apps/liosam}
minutes=60
interval=2
work=bench_output/memory_drive
mode=sam
sim=""
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes="$2"; shift 2 ;;
    --interval) interval="$2"; shift 2 ;;
    --work) work="$2"; shift 2 ;;
    --config) mode="$2"; shift 2 ;;
    --sim) sim="$2"; shift 2 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
[ -x "$liosam" ] || { echo "build first: bash scripts/build.sh" >&2; exit 2; }
mkdir -p "$work"

sim=${sim:-$work/sim}
if [ ! -f "$sim/drive.bag" ]; then
  "$liosam" simulate --scenario drive --out "$sim" >"$work/simulate.log" 2>&1 \
    || { echo "simulate failed, see $work/simulate.log" >&2; exit 1; }
fi
lap_seconds=$(awk 'NR==1{t0=$1} {t=$1} END{printf "%d", t-t0}' "$sim/groundtruth.tum")
laps=$(( (minutes * 60 + lap_seconds - 1) / lap_seconds ))
bag="$work/drive_x$laps.bag"
[ -f "$bag" ] || /usr/bin/python3 bench/repeat_bag.py "$sim/drive.bag" "$bag" "$laps"

config="$work/params_$mode.yaml"
case "$mode" in
  sam) flags="true" ;;
  odom) flags="false" ;;
  *) echo "unknown --config $mode (sam, odom)" >&2; exit 2 ;;
esac
{ cat "$sim/params.yaml"; printf '  gpsEnableFlag: %s\n  loopClosureEnableFlag: %s\n' "$flags" "$flags"; } >"$config"

out="$work/run_$mode"
rm -rf "$out"  # a previous run's trajectory would be sampled as this one's progress
samples="$work/rss_$mode.log"
: >"$samples"
"$liosam" run --bag "$bag" --config "$config" --out "$out" --duration $((minutes * 60)) --quiet &
pid=$!
# One line per sample: newest scan stamp written so far, VmRSS in kB.
while kill -0 "$pid" 2>/dev/null; do
  rss=$(awk '/^VmRSS:/{print $2}' "/proc/$pid/status" 2>/dev/null || true)
  [ -n "$rss" ] || break  # exited (a zombie has no VmRSS)
  stamp=$(tail -n 1 "$out/trajectory_online.tum" 2>/dev/null | cut -d' ' -f1 || true)
  [ -n "$stamp" ] && echo "$stamp $rss" >>"$samples"
  sleep "$interval"
done
# An interrupted run (kill -TERM, exit 130) still writes its outputs: the table covers the
# part it processed.
status=0
wait "$pid" || status=$?
[ "$status" -eq 0 ] || [ "$status" -eq 130 ] || exit "$status"
[ "$status" -eq 0 ] || echo "run interrupted: the table covers the bag time processed"
python3 bench/rss_table.py "$samples" "$out/keyframes.tum" "$(head -n 1 "$sim/groundtruth.tum" | cut -d' ' -f1)" \
  "$out/summary.json"
