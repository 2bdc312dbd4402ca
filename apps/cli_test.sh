#!/usr/bin/env bash
# Bad input to the liosam program: each case must exit non-zero with ONE clear line on stderr
# naming what is wrong, and never crash (exit codes >= 128 are signals).
set -u
liosam="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0

expect_error() {  # expect_error "needle" command...
  local needle="$1"; shift
  "$@" >"$tmp/out" 2>"$tmp/err"
  local code=$?
  local lines
  lines=$(grep -c "error" "$tmp/err")
  if [ "$code" -eq 0 ] || [ "$code" -ge 128 ] || ! grep -q -- "$needle" "$tmp/err" || [ "$lines" -ne 1 ]; then
    echo "FAIL: '$*' exit $code, stderr:"; cat "$tmp/err"; failures=$((failures + 1))
  else
    echo "ok: $* -> $(grep error "$tmp/err")"
  fi
}

echo "not a bag" > "$tmp/text.bag"
printf 'lio_sam:\n  N_SCAN: 0\n' > "$tmp/bad.yaml"

expect_error "no such file" "$liosam" run --bag "$tmp/missing.bag" --out "$tmp/o1"
expect_error "not a ROS1 bag" "$liosam" run --bag "$tmp/text.bag" --out "$tmp/o2"
expect_error "lio_sam/N_SCAN" "$liosam" run --bag "$tmp/text.bag" --config "$tmp/bad.yaml" --out "$tmp/o3"
expect_error "cannot read config" "$liosam" run --bag "$tmp/text.bag" --config "$tmp/none.yaml" --out "$tmp/o4"
expect_error "unknown scenario" "$liosam" simulate --scenario moon --out "$tmp/sim"

# A real bag, but the config names topics it does not have: the error lists those it has.
"$liosam" simulate --scenario walking --duration 1 --out "$tmp/sim" >/dev/null 2>&1 || { echo "FAIL: simulate"; failures=$((failures + 1)); }
printf 'lio_sam:\n  pointCloudTopic: velodyne_points\n' > "$tmp/topics.yaml"
expect_error "imu_raw" "$liosam" run --bag "$tmp/sim/walking.bag" --config "$tmp/topics.yaml" --out "$tmp/o5"
"$liosam" run --bag "$tmp/sim/walking.bag" --list-topics > "$tmp/topics.txt" 2>&1
grep -q "sensor_msgs/PointCloud2" "$tmp/topics.txt" || { echo "FAIL: --list-topics"; cat "$tmp/topics.txt"; failures=$((failures + 1)); }

# Noise-free sensors: the same recording but exact, so a different bag with the same truth.
"$liosam" simulate --scenario walking --duration 1 --noise-free --out "$tmp/sim_exact" >/dev/null 2>&1 || { echo "FAIL: simulate --noise-free"; failures=$((failures + 1)); }
if cmp -s "$tmp/sim/walking.bag" "$tmp/sim_exact/walking.bag" || ! cmp -s "$tmp/sim/groundtruth.tum" "$tmp/sim_exact/groundtruth.tum"; then
  echo "FAIL: simulate --noise-free should change the bag and keep the truth"; failures=$((failures + 1))
fi

# Truncated bag.
head -c 100000 "$tmp/sim/walking.bag" > "$tmp/cut.bag"
expect_error "cut.bag" "$liosam" run --bag "$tmp/cut.bag" --config "$tmp/sim/params.yaml" --out "$tmp/o6"

for sub in run simulate eval demo; do
  "$liosam" "$sub" --help >/dev/null 2>&1 || { echo "FAIL: $sub --help"; failures=$((failures + 1)); }
done

if [ "$failures" -ne 0 ]; then echo "$failures cli check(s) failed"; exit 1; fi
echo "all cli checks passed"
