#!/usr/bin/env bash
# liosam_node end to end: its own ROS master on a free loopback port, the node, and
# `rosbag play` of simulated campus bags (with GPS), in three runs:
#   1x, default queue (3 scans)    20 s bag: must drop nothing and match the offline run
#   4x, queue of 1 scan             20 s bag: may drop scans (counted), never IMU samples or GPS
#                                   fixes; savePCD set, so the map is saved at exit into
#                                   $HOME/savePCDDirectory
#   4x, queue deep enough for all   58 s, 75 m loop (campus --scale 0.06): loops and GPS
#                                   factors as offline, loop markers, the offline trajectory,
#                                   and the keyframes saved at exit at the offline graph poses
# Checks per run: odometry/imu at the IMU rate with one message per IMU sample, one mapping
# odometry per processed scan, every scan accounted for (processed / dropped / before
# initialization), every GPS fix received and given to the graph, path and clouds published,
# a clean exit; where no scan may be dropped, the node's trajectory file identical to the
# offline `liosam run`'s trajectory_online.tum (the estimate at processing time, what the node
# publishes). In the first run also: every RViz topic is advertised and save_map writes
# without touching existing files. Master, node and helper are stopped on exit, pass or fail.
#   node_test.sh LIOSAM_NODE LIOSAM_CLI
# Environment: KEEP=1 (keep the work folder),
#   MEASURE="1 2 4 8 12": instead of the runs above, play the campus bag at each rate with the
#   default queue and report drops and delays only; MEASURE_DURATION (20 s) its length.
# Cost: about 2.5 min on 2 busy cores (simulating and running the loop bag offline ~1 min).
set -euo pipefail
node_bin=$(realpath "$1")
cli=$(realpath "$2")
here=$(cd "$(dirname "$0")" && pwd)
probe="/usr/bin/python3 $here/node_probe.py"
# RATE:QUEUE:EXPECT:SAVE:BAG; EXPECT same = no drop allowed and the offline trajectory.
if [ -n "${MEASURE:-}" ]; then
  runs=$(for r in $MEASURE; do echo "$r:3:report::campus"; done)
else
  runs="1:3:same::campus 4:1:drops:save:campus 4:100000:same:save:loop"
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

ate() { /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["ate_translation_m"]["rmse"])' "$1"; }
yaml_key() { /usr/bin/python3 -c 'import yaml,sys; print(yaml.safe_load(open(sys.argv[1]))["lio_sam"].get(sys.argv[2], sys.argv[3]))' "$@"; }
prepare() {  # prepare NAME SIMULATE_ARGS...: $work/NAME/{sim,offline,bag_stats.json}
  local name=$1 dir="$work/$1"; shift
  echo "== simulate $name ($*) and run offline"
  mkdir -p "$dir"
  "$cli" simulate --scenario campus "$@" --out "$dir/sim" > "$dir/simulate.log" 2>&1
  "$cli" run --bag "$dir"/sim/*.bag --config "$dir/sim/params.yaml" --out "$dir/offline" --quiet > "$dir/offline.log" 2>&1
  "$cli" eval --gt "$dir/sim/groundtruth.tum" --est "$dir/offline/trajectory_online.tum" --json "$dir/offline/eval.json" > /dev/null
  echo "offline: $(wc -l < "$dir/offline/trajectory_online.tum") scans, ATE $(ate "$dir/offline/eval.json") m (online estimate)"
  $probe bag-stats "$dir"/sim/*.bag "$(yaml_key "$dir/sim/params.yaml" gpsTopic odometry/gps)" "$dir/bag_stats.json"
}
prepare campus --duration "${MEASURE_DURATION:-20}"
[ -n "${MEASURE:-}" ] || prepare loop --scale 0.06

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

rosparam set /use_sim_time true         # lag = ROS (bag) time - stamp, with rosbag play --clock

failures=0
first=1
for run in $runs; do
  IFS=: read -r rate queue expect save name <<< "$run"
  dir="$work/$name"
  bag=$(ls "$dir"/sim/*.bag)
  rosparam delete /lio_sam 2>/dev/null || true
  rosparam load "$dir/sim/params.yaml"   # LIO-SAM's way: the file's lio_sam: key -> /lio_sam/...
  if [ "$save" = save ]; then
    rosparam set /lio_sam/savePCD true
    rosparam set /lio_sam/savePCDDirectory "/exit_map_$name/"  # LIO-SAM: relative to $HOME
  fi
  imu_rate=$(yaml_key "$dir/sim/params.yaml" imuRate 200)
  out="$work/run_${name}_${rate}x_q$queue"
  mkdir -p "$out"
  echo "== $name bag at ${rate}x, up to $queue queued scans"
  HOME="$work" "$node_bin" __name:=liosam_node "_trajectory_file:=$out/trajectory.tum" \
    "_summary_file:=$out/summary.json" "_max_queued_scans:=$queue" > "$out/node.log" 2>&1 &
  node_pid=$!
  $probe wait-subscribed /liosam_node 30 points_raw imu_raw "$(yaml_key "$dir/sim/params.yaml" gpsTopic odometry/gps)"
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
  exit_map="$work/exit_map_$name"
  if [ "$save" = save ]; then
    [ -s "$exit_map/map_cloud.pcd" ] && [ -s "$exit_map/keyframes.tum" ] && echo "map saved at exit into $exit_map" \
      || { echo "FAIL: savePCD did not save the map at exit"; failures=$((failures + 1)); }
  fi
  if [ "$save" = save ] && [ "$expect" = same ]; then
    # Path and maps at the graph's poses, corrections included, as `liosam run` saves them.
    cmp -s "$exit_map/keyframes.tum" "$dir/offline/keyframes.tum" && echo "keyframes saved at exit identical to offline keyframes.tum" \
      || { echo "FAIL: keyframes saved at exit differ from the offline graph poses"; failures=$((failures + 1)); }
  fi

  max_drops=$([ "$expect" = same ] && echo 0 || echo 1000000)
  $probe check "$out/probe.json" "$out/summary.json" "$dir/bag_stats.json" "$imu_rate" "$max_drops" || failures=$((failures + 1))
  if [ "$name" = loop ]; then
    $probe check-graph "$out/probe.json" "$out/summary.json" "$dir/offline/summary.json" || failures=$((failures + 1))
  fi
  "$cli" eval --gt "$dir/sim/groundtruth.tum" --est "$out/trajectory.tum" --json "$out/eval.json" > /dev/null
  same=$(cmp -s "$out/trajectory.tum" "$dir/offline/trajectory_online.tum" && echo "identical to offline" || echo "differs from offline")
  echo "ATE node $(ate "$out/eval.json") m vs offline $(ate "$dir/offline/eval.json") m; trajectory $same"
  if [ "$expect" = same ] && [ "$same" != "identical to offline" ]; then
    echo "FAIL: without drops the node's trajectory must be the offline trajectory_online.tum"; failures=$((failures + 1))
  fi
done

if [ -n "${MEASURE:-}" ]; then echo "node_test: measurement only"; exit 0; fi
[ $failures -eq 0 ] && echo "node_test: all checks passed" || echo "node_test: $failures failure(s)"
exit $((failures > 0))
