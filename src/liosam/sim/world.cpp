#include "liosam/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "liosam/sim/random.hpp"

namespace liosam::sim {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

World::World(Terrain terrain, std::vector<Box> boxes, std::vector<Cylinder> cylinders,
             std::vector<Crown> crowns, double cell_size)
    : terrain_(std::move(terrain)),
      boxes_(std::move(boxes)),
      cylinders_(std::move(cylinders)),
      crowns_(std::move(crowns)),
      cell_(cell_size) {
  if (!(cell_size > 0.0)) throw std::invalid_argument("World: cell size must be positive");
  if (boxes_.size() + cylinders_.size() + crowns_.size() >= (1u << kTypeShift))
    throw std::invalid_argument("World: too many primitives");
  buildGrid();
  // Height bounds over the objects' area plus a lidar's reach around it.
  if (!refs_.empty()) {
    constexpr double kReach = 130.0;
    terrain_.buildHeightBounds(x0_ - kReach, y0_ - kReach, x0_ + nx_ * cell_ + kReach,
                               y0_ + ny_ * cell_ + kReach);
  }
}

void World::buildGrid() {
  double xmin = kInf, ymin = kInf, xmax = -kInf, ymax = -kInf;
  top_z_ = -kInf;
  auto grow = [&](double x0, double y0, double x1, double y1, double ztop) {
    xmin = std::min(xmin, x0); ymin = std::min(ymin, y0);
    xmax = std::max(xmax, x1); ymax = std::max(ymax, y1);
    top_z_ = std::max(top_z_, ztop);
  };
  for (const Box& b : boxes_) {
    const double r = footprintRadius(b);
    grow(b.center.x() - r, b.center.y() - r, b.center.x() + r, b.center.y() + r,
         b.center.z() + b.half_size.z());
  }
  for (const Cylinder& c : cylinders_)
    grow(c.cx - c.radius, c.cy - c.radius, c.cx + c.radius, c.cy + c.radius, c.z_max);
  for (const Crown& c : crowns_)
    grow(c.center.x() - c.radius, c.center.y() - c.radius, c.center.x() + c.radius,
         c.center.y() + c.radius, c.center.z() + c.radius);
  if (xmin > xmax) {  // no primitives: an empty 1x1 grid
    nx_ = ny_ = 1;
    x0_ = y0_ = 0.0;
    cell_start_.assign(2, 0);
    refs_.clear();
    return;
  }
  x0_ = xmin - 1e-6;
  y0_ = ymin - 1e-6;
  nx_ = std::max(1, static_cast<int>(std::ceil((xmax - x0_) / cell_)) + 1);
  ny_ = std::max(1, static_cast<int>(std::ceil((ymax - y0_) / cell_)) + 1);
  std::vector<std::vector<std::uint32_t>> cells(static_cast<std::size_t>(nx_) * ny_);
  for (std::uint32_t i = 0; i < boxes_.size(); ++i) {
    const Box& b = boxes_[i];
    const double r = footprintRadius(b);
    insert((kBox << kTypeShift) | i, b.center.x() - r, b.center.y() - r, b.center.x() + r,
           b.center.y() + r, cells);
  }
  for (std::uint32_t i = 0; i < cylinders_.size(); ++i) {
    const Cylinder& c = cylinders_[i];
    insert((kCylinder << kTypeShift) | i, c.cx - c.radius, c.cy - c.radius, c.cx + c.radius,
           c.cy + c.radius, cells);
  }
  for (std::uint32_t i = 0; i < crowns_.size(); ++i) {
    const Crown& c = crowns_[i];
    insert((kCrown << kTypeShift) | i, c.center.x() - c.radius, c.center.y() - c.radius,
           c.center.x() + c.radius, c.center.y() + c.radius, cells);
  }
  cell_start_.assign(cells.size() + 1, 0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    cell_start_[i + 1] = cell_start_[i] + static_cast<std::uint32_t>(cells[i].size());
  refs_.clear();
  refs_.reserve(cell_start_.back());
  for (const auto& c : cells) refs_.insert(refs_.end(), c.begin(), c.end());
}

void World::insert(std::uint32_t ref, double x0, double y0, double x1, double y1,
                   std::vector<std::vector<std::uint32_t>>& cells) const {
  const int i0 = std::clamp(static_cast<int>((x0 - x0_) / cell_), 0, nx_ - 1);
  const int i1 = std::clamp(static_cast<int>((x1 - x0_) / cell_), 0, nx_ - 1);
  const int j0 = std::clamp(static_cast<int>((y0 - y0_) / cell_), 0, ny_ - 1);
  const int j1 = std::clamp(static_cast<int>((y1 - y0_) / cell_), 0, ny_ - 1);
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) cells[static_cast<std::size_t>(j) * nx_ + i].push_back(ref);
}

bool World::cellIndex(double x, double y, int& ix, int& iy) const {
  const double fx = (x - x0_) / cell_, fy = (y - y0_) / cell_;
  if (fx < 0.0 || fy < 0.0 || fx >= nx_ || fy >= ny_) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

void World::testCell(int cell, const Vec3& o, const Vec3& d, std::uint64_t ray_key,
                     double& best_t, Hit& best) const {
  for (std::uint32_t k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
    const std::uint32_t ref = refs_[k];
    const std::uint32_t idx = ref & ((1u << kTypeShift) - 1);
    switch (ref >> kTypeShift) {
      case kBox: {
        const Box& b = boxes_[idx];
        if (auto h = intersect(b, o, d, best_t)) {
          best_t = h->t;
          best.normal = h->normal;
          best.reflectivity = b.reflectivity;
          const bool edge = distanceToEdges(b, o + h->t * d) < kEdgeMargin;
          best.kind = edge ? SurfaceKind::Edge : SurfaceKind::Plane;
        }
        break;
      }
      case kCylinder: {
        const Cylinder& c = cylinders_[idx];
        if (auto h = intersect(c, o, d, best_t)) {
          best_t = h->t;
          best.normal = h->normal;
          best.reflectivity = c.reflectivity;
          best.kind = SurfaceKind::Pole;
        }
        break;
      }
      default: {
        const Crown& c = crowns_[idx];
        if (auto h = intersect(c, o, d, best_t, hashKey(ray_key, idx))) {
          best_t = h->t;
          best.normal = h->normal;
          best.reflectivity = c.reflectivity;
          best.kind = SurfaceKind::Vegetation;
        }
        break;
      }
    }
  }
}

std::optional<Hit> World::raycast(const Vec3& origin, const Vec3& dir_in, double max_range,
                                  std::uint64_t ray_key) const {
  const double norm = dir_in.norm();
  if (!(norm > 0.0) || !(max_range > 0.0)) return std::nullopt;
  const Vec3 d = dir_in / norm;
  double best_t = max_range;
  Hit best;
  bool found = false;
  // Clip the ray's ground track to the grid rectangle, then walk its cells (2-D DDA).
  double t0 = 0.0, t1 = max_range;
  const double lo[2] = {x0_, y0_}, hi[2] = {x0_ + nx_ * cell_, y0_ + ny_ * cell_};
  bool inside = !refs_.empty();
  for (int a = 0; a < 2 && inside; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (origin[a] < lo[a] || origin[a] >= hi[a]) inside = false;
      continue;
    }
    double ta = (lo[a] - origin[a]) / d[a], tb = (hi[a] - origin[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) inside = false;
  }
  if (inside) {
    const Vec3 start = origin + (t0 + 1e-9) * d;
    int ix = std::clamp(static_cast<int>((start.x() - x0_) / cell_), 0, nx_ - 1);
    int iy = std::clamp(static_cast<int>((start.y() - y0_) / cell_), 0, ny_ - 1);
    const int step_x = d.x() > 0.0 ? 1 : -1, step_y = d.y() > 0.0 ? 1 : -1;
    auto boundary = [&](int i, int step, double o, double dd, double base) {
      if (std::abs(dd) < 1e-15) return kInf;
      const double edge = base + (i + (step > 0 ? 1 : 0)) * cell_;
      return (edge - o) / dd;
    };
    double tx = boundary(ix, step_x, origin.x(), d.x(), x0_);
    double ty = boundary(iy, step_y, origin.y(), d.y(), y0_);
    const double dtx = std::abs(d.x()) < 1e-15 ? kInf : cell_ / std::abs(d.x());
    const double dty = std::abs(d.y()) < 1e-15 ? kInf : cell_ / std::abs(d.y());
    double t_cell = t0;
    while (true) {
      // Above every primitive and climbing: nothing more to hit.
      if (d.z() >= 0.0 && origin.z() + t_cell * d.z() > top_z_) break;
      double hit_t = best_t;
      testCell(iy * nx_ + ix, origin, d, ray_key, hit_t, best);
      if (hit_t < best_t) {
        best_t = hit_t;
        found = true;
      }
      const double t_exit = std::min(tx, ty);
      if (best_t <= t_exit || t_exit >= t1) break;
      t_cell = t_exit;
      if (tx < ty) {
        ix += step_x;
        tx += dtx;
        if (ix < 0 || ix >= nx_) break;
      } else {
        iy += step_y;
        ty += dty;
        if (iy < 0 || iy >= ny_) break;
      }
    }
  }
  if (auto t = terrain_.intersect(origin, d, best_t)) {
    best_t = *t;
    const Vec3 p = origin + best_t * d;
    best.normal = terrain_.normal(p.x(), p.y());
    best.kind = SurfaceKind::Ground;
    best.reflectivity = 0.25f;
    found = true;
  }
  if (!found) return std::nullopt;
  best.range = best_t;
  best.point = origin + best_t * d;
  return best;
}

template <typename F>
void World::forEachNear(double x, double y, double r, F&& f) const {
  if (refs_.empty()) return;
  const int i0 = std::max(0, static_cast<int>(std::floor((x - r - x0_) / cell_)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((x + r - x0_) / cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((y - r - y0_) / cell_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((y + r - y0_) / cell_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int c = j * nx_ + i;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) f(refs_[k]);
    }
}

SurfaceQuery World::nearestSurface(const Vec3& p) const {
  const Vec3 n = terrain_.normal(p.x(), p.y());
  SurfaceQuery best{std::abs(p.z() - terrain_.height(p.x(), p.y())) * n.z(), SurfaceKind::Ground};
  const Box* best_box = nullptr;
  // Grow the search square until the best distance found is inside it (exact answer).
  for (double r = cell_;; r *= 2.0) {
    forEachNear(p.x(), p.y(), r, [&](std::uint32_t ref) {
      const std::uint32_t idx = ref & ((1u << kTypeShift) - 1);
      switch (ref >> kTypeShift) {
        case kBox: {
          const double dist = std::abs(signedDistance(boxes_[idx], p));
          if (dist < best.distance) {
            best = {dist, SurfaceKind::Plane};
            best_box = &boxes_[idx];
          }
          break;
        }
        case kCylinder: {
          const double dist = std::abs(signedDistance(cylinders_[idx], p));
          if (dist < best.distance) {
            best = {dist, SurfaceKind::Pole};
            best_box = nullptr;
          }
          break;
        }
        default: {
          const double dist = distanceToVolume(crowns_[idx], p);
          if (dist < best.distance) {
            best = {dist, SurfaceKind::Vegetation};
            best_box = nullptr;
          }
          break;
        }
      }
    });
    if (best.distance <= r || r > (nx_ + ny_) * cell_) break;
  }
  if (best_box && distanceToEdges(*best_box, p) < kEdgeMargin) best.kind = SurfaceKind::Edge;
  return best;
}

double World::distanceToEdge(const Vec3& p) const {
  double best = kInf;
  for (double r = cell_;; r *= 2.0) {
    forEachNear(p.x(), p.y(), r, [&](std::uint32_t ref) {
      if ((ref >> kTypeShift) == kBox)
        best = std::min(best, distanceToEdges(boxes_[ref & ((1u << kTypeShift) - 1)], p));
    });
    if (best <= r || r > (nx_ + ny_) * cell_) break;
  }
  return best;
}

}  // namespace liosam::sim
