#!/usr/bin/env bash
# liosam_node end to end: its own ROS master on a free loopback port, the node, and
# `rosbag play` of a simulated 20 s campus bag, in three runs:
#   1x, default queue (3 scans)    must drop nothing and match the offline run
#   4x, queue deep enough for all   nothing can be dropped: must match the offline run
#   4x, queue of 1 scan             may drop scans (counted), never IMU samples; savePCD set,
#                                   so the map is saved at exit into $HOME/savePCDDirectory
# Checks per run: odometry/imu at the IMU rate with one message per IMU sample, one mapping
# odometry per processed scan, every scan accounted for (processed / dropped / before
# initialization), path and clouds published, a clean exit; where no scan is dropped, the
# node's trajectory ATE within ATE_MARGIN of the offline `liosam run` ATE (and whether the
# trajectories are identical). In the first run also: every RViz topic is advertised and
# save_map writes without touching existing files. Master, node and helper are stopped on
# exit, pass or fail.
#   node_test.sh LIOSAM_NODE LIOSAM_CLI
# Environment: ATE_MARGIN (0.01 m), KEEP=1 (keep the work folder),
#   MEASURE="1 2 4 8 12": instead of the runs above, play at each rate with the default queue
#   and report drops and delays only.
set -euo pipefail
node_bin=$(realpath "$1")
cli=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
probe="/usr/bin/python3 $here/node_probe.py"
ate_margin=${ATE_MARGIN:-0.01}
if [ -n "${MEASURE:-}" ]; then
  runs=$(for r in $MEASURE; do echo "$r:3:report"; done)
else
  runs="1:3:same 4:100000:same 4:1:drops:save"
fi

for tool in rosmaster rosbag rosparam roslaunch /usr/bin/python3; do
  command -v "$tool" >/dev/null || { echo "node_test: '$tool' missing (apt-get install python3-rosbag python3-rosmaster python3-roslaunch)"; exit 1; }
done

work=$(mktemp -d /tmp/liosam_node_test.XXXXXX)
export ROS_HOME="$work/ros_home" ROS_LOG_DIR="$work/ros_log" ROS_IP=127.0.0.1
unset ROS_HOSTNAME ROS_NAMESPACE
port=$(/usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"

master_pid="" node_pid="" probe_pid=""
stop() {  # stop PID [SIGNAL]: SIGINT (or SIGNAL), up to 20 s, then SIGKILL; returns the exit code
  local pid=$1 sig=${2:-INT} code=0
  [ -n "$pid" ] || return 0
  kill -"$sig" "$pid" 2>/dev/null || true
  for _ in $(seq 200); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  if kill -0 "$pid" 2>/dev/null; then echo "node_test: pid $pid ignored SIGINT, killing"; kill -KILL "$pid" 2>/dev/null || true; fi
  wait "$pid" 2>/dev/null || code=$?
  return $code
}
cleanup() {
  local code=$?
  stop "$probe_pid" || true
  stop "$node_pid" || true
  stop "$master_pid" TERM || true  # background jobs of a script ignore SIGINT; rosmaster keeps that
  if [ "${KEEP:-0}" = 1 ] || [ $code -ne 0 ]; then echo "node_test: work folder kept: $work"; else rm -rf "$work"; fi
  exit $code
}
trap cleanup EXIT
trap 'exit 130' INT TERM

echo "== launch file"
# The build folder of the node is the ROS package `liosam`: run.launch must resolve to it.
launched=$(ROS_PACKAGE_PATH="$(dirname "$node_bin")" roslaunch --args /liosam_node liosam run.launch rviz:=false)
case "$launched" in
  *"$node_bin "*) echo "run.launch starts $node_bin" ;;
  *) echo "FAIL: run.launch starts '$launched', not $node_bin"; exit 1 ;;
esac

echo "== simulate and run offline"
"$cli" simulate --scenario campus --duration 20 --out "$work/sim" > "$work/simulate.log" 2>&1
bag=$(ls "$work"/sim/*.bag)
"$cli" run --bag "$bag" --config "$work/sim/params.yaml" --out "$work/offline" --quiet > "$work/offline.log" 2>&1
"$cli" eval --gt "$work/sim/groundtruth.tum" --est "$work/offline/trajectory_online.tum" --json "$work/offline/eval.json" > /dev/null
ate() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["ate_translation_m"]["rmse"])' "$1"; }
offline_ate=$(ate "$work/offline/eval.json")
offline_scans=$(wc -l < "$work/offline/trajectory_online.tum")
echo "offline: $offline_scans scans, ATE $offline_ate m"
$probe bag-stats "$bag" "$work/bag_stats.json"
imu_rate=$(/usr/bin/python3 -c 'import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))["lio_sam"].get("imuRate", 200))' "$work/sim/params.yaml")

echo "== ROS master on port $port"
rosmaster --core -p "$port" > "$work/master.log" 2>&1 &
master_pid=$!
$probe wait-master 20
expect_config_error() {  # expect_config_error NEEDLE ARGS...: exit code 2 and a message naming it
  local needle=$1 code=0; shift
  timeout 30 "$node_bin" "$@" > "$work/bad_node.log" 2>&1 || code=$?
  if [ $code -ne 2 ] || ! grep -q -- "$needle" "$work/bad_node.log"; then
    echo "FAIL: liosam_node $* exited $code without naming '$needle':"; cat "$work/bad_node.log"; exit 1
  fi
  echo "bad configuration refused: $(grep -- "$needle" "$work/bad_node.log" | head -1)"
}
expect_config_error "no parameters under '/lio_sam'" __name:=bad_node
printf 'lio_sam:\n  N_SCAN: 0\n' > "$work/bad.yaml"
expect_config_error "lio_sam/N_SCAN" __name:=bad_node "_config_file:=$work/bad.yaml"

rosparam load "$work/sim/params.yaml"   # LIO-SAM's way: the file's lio_sam: key -> /lio_sam/...
rosparam set /use_sim_time true         # lag = ROS (bag) time - stamp, with rosbag play --clock

failures=0
first=1
for run in $runs; do
  IFS=: read -r rate queue expect save <<< "$run"
  if [ "$save" = save ]; then
    rosparam set /lio_sam/savePCD true
    rosparam set /lio_sam/savePCDDirectory /exit_map/  # LIO-SAM: relative to $HOME
  fi
  out="$work/run_${rate}x_q$queue"
  mkdir -p "$out"
  echo "== ${rate}x, up to $queue queued scans"
  HOME="$work" "$node_bin" __name:=liosam_node "_trajectory_file:=$out/trajectory.tum" \
    "_summary_file:=$out/summary.json" "_max_queued_scans:=$queue" > "$out/node.log" 2>&1 &
  node_pid=$!
  $probe wait-subscribed /liosam_node 30 points_raw imu_raw
  $probe record "$out/probe.json" "$out/probe.ready" > "$out/probe.log" 2>&1 &
  probe_pid=$!
  for _ in $(seq 300); do [ -e "$out/probe.ready" ] && break; sleep 0.1; done
  [ -e "$out/probe.ready" ] || { echo "probe did not connect"; cat "$out/probe.log"; exit 1; }
  [ $first = 1 ] && $probe rviz-topics "$here/../launch/rviz.rviz"

  start=$(date +%s.%N)
  rosbag play --clock -q -d 1 -r "$rate" "$bag" > "$out/play.log" 2>&1
  echo "played in $(/usr/bin/python3 -c "import sys; print('%.1f' % ($(date +%s.%N) - $start))") s"
  # Let the estimator finish the last scans (it is idle once the queue is empty).
  sleep 2

  if [ $first = 1 ]; then
    maps="$work/maps"
    mkdir -p "$maps" && echo "user file" > "$maps/map_cloud.pcd" && echo "keep" > "$maps/notes.txt"
    $probe save-map /liosam_node "$maps" 0.2
    $probe save-map /liosam_node "$maps" 0.5
    for f in map_cloud_1.pcd map_edges_1.pcd map_planes_1.pcd keyframes_1.tum map_cloud_2.pcd keyframes_2.tum; do
      [ -s "$maps/$f" ] || { echo "FAIL: save_map did not write $f"; failures=$((failures + 1)); }
    done
    [ "$(cat "$maps/map_cloud.pcd")" = "user file" ] && [ "$(cat "$maps/notes.txt")" = keep ] \
      || { echo "FAIL: save_map touched existing files"; failures=$((failures + 1)); }
  fi
  first=0

  # The node first: at exit it processes the scans still waiting (as `liosam run` does at the
  # end of a bag) and publishes them, which the probe must still see.
  node_code=0
  stop "$node_pid" || node_code=$?
  node_pid=""
  sleep 0.5
  stop "$probe_pid" || true
  probe_pid=""
  if [ $node_code -ne 0 ]; then echo "FAIL: node exited with $node_code"; tail -20 "$out/node.log"; failures=$((failures + 1)); continue; fi
  if [ "$save" = save ]; then
    [ -s "$work/exit_map/map_cloud.pcd" ] && [ -s "$work/exit_map/keyframes.tum" ] && echo "map saved at exit into $work/exit_map" \
      || { echo "FAIL: savePCD did not save the map at exit"; failures=$((failures + 1)); }
  fi

  max_drops=$([ "$expect" = same ] && echo 0 || echo 1000000)
  $probe check "$out/probe.json" "$out/summary.json" "$work/bag_stats.json" "$imu_rate" "$max_drops" || failures=$((failures + 1))
  "$cli" eval --gt "$work/sim/groundtruth.tum" --est "$out/trajectory.tum" --json "$out/eval.json" > /dev/null
  node_ate=$(ate "$out/eval.json")
  same=$(cmp -s "$out/trajectory.tum" "$work/offline/trajectory_online.tum" && echo "identical to offline" || echo "differs from offline")
  echo "ATE node $node_ate m vs offline $offline_ate m; trajectory $same"
  if [ "$expect" = same ] && ! /usr/bin/python3 -c 'import sys; sys.exit(abs(float(sys.argv[1]) - float(sys.argv[2])) > float(sys.argv[3]))' \
      "$node_ate" "$offline_ate" "$ate_margin"; then
    echo "FAIL: ATE differs from the offline run by more than $ate_margin m"; failures=$((failures + 1))
  fi
done

if [ -n "${MEASURE:-}" ]; then echo "node_test: measurement only"; exit 0; fi
[ $failures -eq 0 ] && echo "node_test: all checks passed" || echo "node_test: $failures failure(s)"
exit $((failures > 0))
