#include "liosam/sim/lidar_simulator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "liosam/sim/random.hpp"

namespace liosam::sim {
namespace {

struct RaySlot {
  bool valid = false;
  LidarPoint point;
};

void castColumn(const World& world, const TrajectoryModel& trajectory, const Pose& T_imu_lidar,
                const LidarModel& model, double t_start, std::uint64_t scan_key,
                const ScanOptions& options, int column, RaySlot* slots) {
  const double az = model.azimuth(column);
  const double ca = std::cos(az), sa = std::sin(az);
  // Exact poses at the column's first and last firing; the rings in between (tens of
  // microseconds apart) are interpolated, which is exact to first order in that interval.
  const double dt_first = model.firingTime(0, column) - model.ring_time_offsets[0];
  double span = 0.0;
  for (double off : model.ring_time_offsets) span = std::max(span, off);
  const Pose A = trajectory.pose(t_start + dt_first) * T_imu_lidar;
  const Pose B = span > 0.0 ? trajectory.pose(t_start + dt_first + span) * T_imu_lidar : A;
  const Quat qa(A.linear()), qb(B.linear());
  for (int ring = 0; ring < model.rings(); ++ring) {
    RaySlot& slot = slots[ring];
    slot.valid = false;
    const double dt = model.firingTime(ring, column);
    const double f = span > 0.0 ? model.ring_time_offsets[ring] / span : 0.0;
    Pose T_world_lidar = Pose::Identity();
    T_world_lidar.linear() = qa.slerp(f, qb).toRotationMatrix();
    T_world_lidar.translation() = (1.0 - f) * A.translation() + f * B.translation();
    const double el = model.elevations[ring];
    const Vec3 dir_lidar(std::cos(el) * ca, std::cos(el) * sa, std::sin(el));
    const Vec3 dir_world = T_world_lidar.linear() * dir_lidar;
    const std::uint64_t key = hashKey(scan_key, static_cast<std::uint64_t>(ring),
                                      static_cast<std::uint64_t>(column));
    const auto hit = world.raycast(T_world_lidar.translation(), dir_world, model.max_range, key);
    CounterRng rng(key);
    double range = hit ? hit->range : model.max_range;
    bool returned = hit.has_value();
    float intensity = 0.f;
    if (hit) {
      const double cos_inc = std::abs(hit->normal.dot(dir_world));
      intensity = static_cast<float>(255.0 * hit->reflectivity * std::sqrt(cos_inc));
    }
    if (options.noise) {
      if (rng.uniform() < model.spurious_rate) {  // dust, rain, multipath: a short ghost
        range = rng.uniform(model.min_range, range);
        returned = true;
        intensity = static_cast<float>(rng.uniform(0.0, 20.0));
      } else {
        range += model.range_noise * rng.gaussian();
        intensity += static_cast<float>(3.0 * rng.gaussian());
      }
    }
    if (!returned || range < model.min_range || range > model.max_range) continue;
    const Vec3 p = range * dir_lidar;
    slot.valid = true;
    slot.point.x = static_cast<float>(p.x());
    slot.point.y = static_cast<float>(p.y());
    slot.point.z = static_cast<float>(p.z());
    slot.point.intensity = std::clamp(intensity, 0.f, 255.f);
    if (options.with_ring_time) {
      slot.point.ring = ring;
      slot.point.time = static_cast<float>(dt);
    } else {
      slot.point.ring = -1;
      slot.point.time = std::nanf("");
    }
  }
}

}  // namespace

LidarScan simulateScan(const World& world, const TrajectoryModel& trajectory,
                       const Pose& T_imu_lidar, const LidarModel& model, double t_start,
                       std::uint64_t scan_index, const ScanOptions& options) {
  const int rings = model.rings(), columns = model.columns;
  std::vector<RaySlot> slots(static_cast<std::size_t>(rings) * columns);
  const std::uint64_t scan_key = hashKey(options.seed, 0x5ca7ull, scan_index);
  auto run = [&](int c0, int c1) {
    for (int c = c0; c < c1; ++c)
      castColumn(world, trajectory, T_imu_lidar, model, t_start, scan_key, options, c,
                 &slots[static_cast<std::size_t>(c) * rings]);
  };
  if (options.parallel) {
    tbb::parallel_for(tbb::blocked_range<int>(0, columns, 16),
                      [&](const tbb::blocked_range<int>& r) { run(r.begin(), r.end()); });
  } else {
    run(0, columns);
  }
  LidarScan scan;
  scan.stamp = t_start;
  scan.frame_id = model.frame_id;
  scan.has_ring = scan.has_time = options.with_ring_time;
  scan.points.reserve(slots.size());
  if (model.ouster_style) {
    for (int r = 0; r < rings; ++r)
      for (int c = 0; c < columns; ++c) {
        const RaySlot& s = slots[static_cast<std::size_t>(c) * rings + r];
        if (s.valid) scan.points.push_back(s.point);
      }
  } else {
    for (const RaySlot& s : slots)
      if (s.valid) scan.points.push_back(s.point);
  }
  return scan;
}

}  // namespace liosam::sim
