#include "liosam/sim/world_builder.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "liosam/sim/random.hpp"

namespace liosam::sim {
namespace {

constexpr double kPi = 3.141592653589793;

// Spatial hash of path samples for clearance checks.
class PathIndex {
 public:
  explicit PathIndex(const std::vector<PathState>& path) : path_(path) {
    for (std::size_t i = 0; i < path.size(); ++i) cells_[key(path[i].xy)].push_back(i);
  }
  /// Smallest distance from the path to a footprint described by `dist(p)` (2-D distance from
  /// a path point to the footprint), considering samples within `reach` of `center`.
  template <typename F>
  double distance(const Vec2& center, double reach, F&& dist) const {
    double best = std::numeric_limits<double>::infinity();
    const int r = static_cast<int>(std::ceil(reach / kCell));
    const auto [cx, cy] = cell(center);
    for (int j = cy - r; j <= cy + r; ++j)
      for (int i = cx - r; i <= cx + r; ++i) {
        const auto it = cells_.find(pack(i, j));
        if (it == cells_.end()) continue;
        for (std::size_t k : it->second) best = std::min(best, dist(path_[k].xy));
      }
    return best;
  }

 private:
  static constexpr double kCell = 5.0;
  static std::pair<int, int> cell(const Vec2& p) {
    return {static_cast<int>(std::floor(p.x() / kCell)), static_cast<int>(std::floor(p.y() / kCell))};
  }
  // Both halves as unsigned 32-bit words: shifting a negative signed value is undefined.
  static std::int64_t pack(int i, int j) {
    const std::uint64_t hi = static_cast<std::uint32_t>(i), lo = static_cast<std::uint32_t>(j);
    return static_cast<std::int64_t>((hi << 32) | lo);
  }
  static std::int64_t key(const Vec2& p) { const auto [i, j] = cell(p); return pack(i, j); }
  const std::vector<PathState>& path_;
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells_;
};

double rectDistance(const Vec2& p, const Vec2& c, double yaw, double hx, double hy) {
  const Vec2 q = p - c;
  const double u = std::abs(std::cos(yaw) * q.x() + std::sin(yaw) * q.y()) - hx;
  const double v = std::abs(-std::sin(yaw) * q.x() + std::cos(yaw) * q.y()) - hy;
  return std::hypot(std::max(u, 0.0), std::max(v, 0.0)) + std::min(std::max(u, v), 0.0);
}

// A box standing on the terrain: bottom buried below the lowest corner, `height` above the
// highest (or, with `lift`, floating `lift` above the highest: a car body).
Box standingBox(const Terrain& terrain, const Vec2& c, double yaw, double hx, double hy,
                double height, double lift, float reflectivity) {
  double lo = terrain.height(c.x(), c.y()), hi = lo;
  for (int sx = -1; sx <= 1; sx += 2)
    for (int sy = -1; sy <= 1; sy += 2) {
      const Vec2 p = c + Vec2(std::cos(yaw) * sx * hx - std::sin(yaw) * sy * hy,
                              std::sin(yaw) * sx * hx + std::cos(yaw) * sy * hy);
      const double h = terrain.height(p.x(), p.y());
      lo = std::min(lo, h);
      hi = std::max(hi, h);
    }
  const double z0 = lift > 0.0 ? hi + lift : lo - 0.5;
  const double z1 = lift > 0.0 ? z0 + height : hi + height;
  Box b;
  b.center = Vec3(c.x(), c.y(), 0.5 * (z0 + z1));
  b.yaw = yaw;
  b.half_size = Vec3(hx, hy, 0.5 * (z1 - z0));
  b.reflectivity = reflectivity;
  return b;
}

struct Placer {
  const WorldParams& params;
  const Terrain& terrain;
  const std::vector<PathState>& path;
  const PathIndex& index;
  const std::vector<Box>& keep_out;  // corridor walls: nothing may overlap them
  CounterRng& rng;

  // A random spot beside the path: sample, side, offset beyond the clearance.
  Vec2 beside(double offset_lo, double offset_hi, double* heading) {
    const PathState& s = path[static_cast<std::size_t>(rng.uniform() * path.size()) % path.size()];
    const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
    const double off = params.clearance + rng.uniform(offset_lo, offset_hi);
    *heading = s.heading;
    return s.xy + side * off * Vec2(-std::sin(s.heading), std::cos(s.heading));
  }
  bool clearOfPath(const Vec2& c, double reach, double yaw, double hx, double hy) const {
    const double d = index.distance(c, reach + params.clearance,
                                    [&](const Vec2& p) { return rectDistance(p, c, yaw, hx, hy); });
    if (d < params.clearance) return false;
    for (const Box& k : keep_out) {
      const Vec2 kc = k.center.head<2>();
      if ((kc - c).norm() > footprintRadius(k) + reach + 3.0) continue;
      // Conservative: any footprint corner or the centre within 3 m of the keep-out box.
      for (int sx = -1; sx <= 1; ++sx)
        for (int sy = -1; sy <= 1; ++sy) {
          const Vec2 p = c + Vec2(std::cos(yaw) * sx * hx - std::sin(yaw) * sy * hy,
                                  std::sin(yaw) * sx * hx + std::cos(yaw) * sy * hy);
          if (rectDistance(p, kc, k.yaw, k.half_size.x(), k.half_size.y()) < 3.0) return false;
        }
    }
    return true;
  }
};

}  // namespace

FlatZone corridorFloor(const CorridorSpec& c) {
  FlatZone z;
  const Vec2 mid = c.start + 0.5 * c.length * Vec2(std::cos(c.heading), std::sin(c.heading));
  z.cx = mid.x();
  z.cy = mid.y();
  z.yaw = c.heading;
  z.half_length = 0.5 * c.length + 5.0;
  z.half_width = c.half_width + 3.0;
  z.margin = 15.0;
  z.height = c.floor_z;
  return z;
}

World buildWorld(const WorldParams& params, Terrain terrain, const std::vector<PathState>& path,
                 std::uint64_t seed) {
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Crown> crowns;
  std::vector<Box> keep_out;
  if (params.corridor) {
    const CorridorSpec& c = *params.corridor;
    const Vec2 dir(std::cos(c.heading), std::sin(c.heading)), left(-dir.y(), dir.x());
    const Vec2 mid = c.start + 0.5 * c.length * dir;
    const double t = 0.3;  // wall thickness
    for (double side : {-1.0, 1.0}) {
      const Vec2 wc = mid + side * (c.half_width + 0.5 * t) * left;
      Box w;
      w.center = Vec3(wc.x(), wc.y(), c.floor_z + 0.5 * (c.height + 0.5) - 0.5);
      w.yaw = c.heading;
      w.half_size = Vec3(0.5 * c.length, 0.5 * t, 0.5 * (c.height + 0.5));
      w.reflectivity = 0.5f;
      keep_out.push_back(w);
    }
    Box roof;
    roof.center = Vec3(mid.x(), mid.y(), c.floor_z + c.height + 0.25);
    roof.yaw = c.heading;
    roof.half_size = Vec3(0.5 * c.length, c.half_width + t, 0.25);
    roof.reflectivity = 0.5f;
    keep_out.push_back(roof);
    boxes.insert(boxes.end(), keep_out.begin(), keep_out.end());
  }
  if (path.size() < 2) return World(std::move(terrain), std::move(boxes), {}, {});
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i].xy - path[i - 1].xy).norm();
  const double km = std::max(length, 50.0) / 1000.0;
  const PathIndex index(path);
  CounterRng rng(hashKey(seed, 0x3041d));
  Placer placer{params, terrain, path, index, keep_out, rng};
  auto count = [&](double per_km) { return static_cast<int>(std::lround(per_km * km)); };
  constexpr int kAttempts = 8;

  // One draw per statement, in the order the GCC-built simulator always made them (GCC
  // evaluates function arguments right to left): argument and operand order is the
  // compiler's choice, and the world must not depend on the compiler.
  for (int n = count(params.buildings), i = 0; i < n; ++i)
    for (int a = 0; a < kAttempts; ++a) {
      const double hx = rng.uniform(4.0, 20.0), hy = rng.uniform(3.0, 12.0);
      double heading;
      const Vec2 c = placer.beside(2.0 + hy, params.band + hy, &heading);
      // Half the buildings line up with the street, the others turn freely.
      const double yaw = rng.uniform() < 0.5 ? heading + rng.uniform(-0.08, 0.08)
                                             : rng.uniform(0.0, kPi);
      if (!placer.clearOfPath(c, std::hypot(hx, hy), yaw, hx, hy)) continue;
      const auto reflectivity = static_cast<float>(rng.uniform(0.3, 0.8));
      const double height = rng.uniform(4.0, 22.0);
      boxes.push_back(standingBox(terrain, c, yaw, hx, hy, height, 0.0, reflectivity));
      break;
    }
  for (int n = count(params.walls), i = 0; i < n; ++i)
    for (int a = 0; a < kAttempts; ++a) {
      const double hx = rng.uniform(2.5, 15.0), hy = 0.15;
      double heading;
      const Vec2 c = placer.beside(0.5, 0.5 * params.band, &heading);
      const double turn = rng.uniform() < 0.6 ? 0.0 : 0.5 * kPi;
      const double yaw = heading + turn + rng.uniform(-0.2, 0.2);
      if (!placer.clearOfPath(c, hx, yaw, hx, hy)) continue;
      const auto reflectivity = static_cast<float>(rng.uniform(0.4, 0.7));
      const double height = rng.uniform(0.8, 2.5);
      boxes.push_back(standingBox(terrain, c, yaw, hx, hy, height, 0.0, reflectivity));
      break;
    }
  for (int n = count(params.cars), i = 0; i < n; ++i)
    for (int a = 0; a < kAttempts; ++a) {
      double heading;
      const Vec2 c = placer.beside(1.2, 2.5, &heading);
      const double hx = rng.uniform(2.0, 2.5), hy = rng.uniform(0.85, 1.0);
      const double jitter = rng.uniform(-0.1, 0.1);
      const double yaw = heading + jitter + (rng.uniform() < 0.5 ? kPi : 0.0);
      if (!placer.clearOfPath(c, std::hypot(hx, hy), yaw, hx, hy)) continue;
      const auto reflectivity = static_cast<float>(rng.uniform(0.6, 0.95));
      const double height = rng.uniform(1.1, 1.5);
      boxes.push_back(standingBox(terrain, c, yaw, hx, hy, height, 0.25, reflectivity));
      break;
    }
  for (int n = count(params.poles), i = 0; i < n; ++i)
    for (int a = 0; a < kAttempts; ++a) {
      double heading;
      const Vec2 c = placer.beside(0.3, 3.0, &heading);
      const double r = rng.uniform(0.06, 0.15);
      if (!placer.clearOfPath(c, r, 0.0, r, r)) continue;
      const double g = terrain.height(c.x(), c.y());
      cylinders.push_back({c.x(), c.y(), g - 0.3, g + rng.uniform(3.0, 8.0), r, 0.7f});
      break;
    }
  for (int n = count(params.trees), i = 0; i < n; ++i)
    for (int a = 0; a < kAttempts; ++a) {
      double heading;
      const Vec2 c = placer.beside(0.5, params.band, &heading);
      const double r = rng.uniform(0.12, 0.35);
      const double crown = rng.uniform(1.2, 3.5);
      if (!placer.clearOfPath(c, r, 0.0, r, r)) continue;
      const double g = terrain.height(c.x(), c.y());
      const double trunk = rng.uniform(1.8, 3.5);
      cylinders.push_back({c.x(), c.y(), g - 0.3, g + trunk + 0.5 * crown, r, 0.35f});
      // The crown must stay off the path's head room: shift it up where it would overhang.
      const double overhang = crown - (index.distance(c, crown + params.clearance,
                                                      [&](const Vec2& p) { return (p - c).norm(); }) -
                                       1.0);
      const double lift = overhang > 0.0 ? 2.5 : 0.0;
      crowns.push_back({Vec3(c.x(), c.y(), g + trunk + crown + lift), crown,
                        rng.uniform(0.5, 1.2), static_cast<float>(rng.uniform(0.15, 0.35))});
      break;
    }
  return World(std::move(terrain), std::move(boxes), std::move(cylinders), std::move(crowns));
}

}  // namespace liosam::sim
