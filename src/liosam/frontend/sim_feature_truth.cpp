#include "liosam/frontend/sim_feature_truth.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "liosam/frontend/projection.hpp"

namespace liosam::frontend::test {

const char* toString(Site site) {
  switch (site) {
    case Site::Ground: return "ground";
    case Site::Building: return "building";
    case Site::Wall: return "wall";
    case Site::Car: return "car";
    case Site::Pole: return "pole";
    case Site::Trunk: return "trunk";
    case Site::Foliage: return "foliage";
  }
  return "?";
}

WorldTruth::WorldTruth(const sim::World& world) : world_(world) {
  for (const sim::Box& b : world.boxes()) {
    const double bottom = b.center.z() - b.half_size.z();
    const bool lifted = bottom > world.terrain().height(b.center.x(), b.center.y());
    box_site_.push_back(lifted ? Site::Car : b.half_size.y() < 0.2 ? Site::Wall : Site::Building);
  }
  for (const sim::Cylinder& c : world.cylinders()) {  // a trunk carries a crown
    const auto& crowns = world.crowns();
    const bool trunk = std::any_of(crowns.begin(), crowns.end(), [&](const sim::Crown& k) {
      return std::hypot(k.center.x() - c.cx, k.center.y() - c.cy) < 1e-6;
    });
    cylinder_site_.push_back(trunk ? Site::Trunk : Site::Pole);
  }
}

SurfaceTruth WorldTruth::at(const Vec3& p, double on_surface) const {
  const sim::Terrain& terrain = world_.terrain();
  const double ground =
      std::abs(p.z() - terrain.height(p.x(), p.y())) * terrain.normal(p.x(), p.y()).z();
  SurfaceTruth t;
  t.surface_distance = ground;
  for (std::size_t i = 0; i < world_.boxes().size(); ++i) {
    const sim::Box& b = world_.boxes()[i];
    const double d = std::abs(sim::signedDistance(b, p));
    if (d < t.surface_distance) t = {box_site_[i], d, t.line_distance};
    double line = sim::distanceToEdges(b, p);
    if (box_site_[i] != Site::Car) line = std::min(line, std::hypot(d, ground));  // crease
    t.line_distance = std::min(t.line_distance, line);
  }
  for (std::size_t i = 0; i < world_.cylinders().size(); ++i) {
    const double d = std::abs(sim::signedDistance(world_.cylinders()[i], p));
    if (d < t.surface_distance) t = {cylinder_site_[i], d, t.line_distance};
  }
  if (t.surface_distance > on_surface) {
    for (const sim::Crown& c : world_.crowns()) {
      if (sim::distanceToVolume(c, p) == 0.0) return {Site::Foliage, 0.0, t.line_distance};
    }
  }
  return t;
}

void FeatureQuality::add(const FeatureQuality& o) {
  edges += o.edges;
  edges_ok += o.edges_ok;
  planes += o.planes;
  planes_ok += o.planes_ok;
  for (const auto& [site, n] : o.wrong_edges) wrong_edges[site] += n;
}

double FeatureQuality::edgeShare() const {
  return static_cast<double>(edges_ok) / static_cast<double>(std::max<std::size_t>(edges, 1));
}

double FeatureQuality::planeShare() const {
  return static_cast<double>(planes_ok) / static_cast<double>(std::max<std::size_t>(planes, 1));
}

double FeatureQuality::edgesOnFaces() const {
  std::size_t n = 0;
  for (Site s : {Site::Building, Site::Wall, Site::Car}) {
    n += wrong_edges.count(s) ? wrong_edges.at(s) : 0;
  }
  return static_cast<double>(n) / static_cast<double>(std::max<std::size_t>(edges, 1));
}

namespace {

/// Distance from each kept point to its nearer same-surface ring neighbour (0 if none).
std::vector<double> neighbourSpacing(const ProjectedScan& scan, const PointCloud& cloud) {
  std::vector<double> spacing(cloud.size(), 0.0);
  for (int r = 0; r < scan.rows; ++r) {
    const int begin = scan.row_begin[r], end = scan.row_begin[r + 1];
    for (int i = begin; i < end; ++i) {
      double nearest = 0.0;
      for (int j : {i == begin ? end - 1 : i - 1, i + 1 == end ? begin : i + 1}) {
        const int gap = std::abs(scan.points[j].column - scan.points[i].column);
        const bool near = std::min(gap, scan.columns - gap) <= 2;
        const float jump = std::abs(scan.points[j].range - scan.points[i].range);
        if (j == i || !near || jump > 0.3f) continue;
        const double d = (cloud[j] - cloud[i]).cast<double>().norm();
        nearest = nearest == 0.0 ? d : std::min(nearest, d);
      }
      spacing[i] = nearest;
    }
  }
  return spacing;
}

}  // namespace

FeatureQuality featureQuality(const sim::World& world, double range_noise, const Pose& T,
                              const LidarScan& scan, const FrontEndResult& r,
                              const Config& config) {
  const WorldTruth truth(world);
  const double tolerance = 3.0 * range_noise;
  ProjectionCounts counts;
  const ProjectedScan projected = projectToRangeImage(scan.points, config.lidar, &counts);
  if (projected.points.size() != r.features.cloud.size()) {
    throw std::invalid_argument("featureQuality: the scan is not the one processed");
  }
  const std::vector<double> spacing = neighbourSpacing(projected, r.features.cloud);
  std::map<std::array<float, 3>, std::size_t> index;
  for (std::size_t i = 0; i < r.features.cloud.size(); ++i) {
    const auto& p = r.features.cloud[i];
    index[{p.x(), p.y(), p.z()}] = i;
  }
  FeatureQuality q;
  q.edges = r.features.edges.size();
  q.planes = r.features.planes.size();
  for (const auto& p : r.features.edges) {
    const SurfaceTruth t = truth.at(T * p.cast<double>(), tolerance);
    const bool cylinder =
        (t.site == Site::Pole || t.site == Site::Trunk) && t.surface_distance <= tolerance;
    const double s = spacing.at(index.at({p.x(), p.y(), p.z()}));
    const bool ok = cylinder || t.line_distance <= tolerance + s;
    q.edges_ok += ok;
    if (!ok) ++q.wrong_edges[t.site];
  }
  for (const auto& p : r.features.planes) {
    const SurfaceTruth t = truth.at(T * p.cast<double>(), tolerance);
    q.planes_ok += (t.site == Site::Ground || t.site == Site::Building || t.site == Site::Wall ||
                    t.site == Site::Car) &&
                   t.surface_distance <= 0.5 * config.features.odometry_surf_leaf;
  }
  return q;
}

void report(const std::string& what, const FeatureQuality& q) {
  std::cout << what << ": " << q.edges << " edges, " << 100 * q.edgeShare() << " % on edges";
  if (!q.wrong_edges.empty()) {
    std::cout << " (wrong:";
    for (const auto& [site, n] : q.wrong_edges) std::cout << ' ' << n << ' ' << toString(site);
    std::cout << ")";
  }
  std::cout << "; " << q.planes << " planes, " << 100 * q.planeShare() << " % on planes\n";
}

}  // namespace liosam::frontend::test
