// How far scan-to-map registration lands from the truth when everything else is exact, on
// a simulated scenario, and how the first step from the truth splits over the matched points.
//
//   registration_bias_benchmark [--scenario park] [--from 0] [--duration 60] [--keyframes 25]
//       [--chain] [--imu-deskew [--noisy-imu]] [--noise-free] [--drop-edges-on SITE]
//       [--drop-planes-on SITE] [--edge-leaf M] [--plane-leaf M] [--scan-plane-leaf M]
//       [--trace FILE]
//
// Each scan is de-skewed with the true trajectory and registered, from its true pose, to a
// local map of earlier keyframes' features placed at their true poses (a keyframe per metre,
// the newest `--keyframes` kept, as the odometry's sub-keyframes). Unbiased registration
// would stay at the truth on average. The first table gives the mean offset along the
// direction of travel, across it and up, and the heading offset; a steady offset along the
// travel is a scale error of the odometry. The second splits the Gauss-Newton step taken at
// the truth by what each matched point lies on (sim_feature_truth.hpp) and whether it is
// ahead of the sensor or behind it (its part along the travel and in heading), with the mean
// residual toward the sensor (positive: the scan's point is nearer the sensor than the map's
// line or plane). Last, where edge matches on trunks and poles sit: on the park, the scan's
// silhouette point 49 mm (rms 85) outward of the map line, which runs 23 mm inside the trunk:
// the 5 neighbours mix both silhouettes, seen from several places; and the same for the left
// and the right silhouettes as the sensor sees them, with each side's part of the heading
// step (park: 54 and 44 mm, -0.22 and +0.08 mrad per scan). The split is of that one step,
// not a cause: on the park the trunks take most of it, yet removing their features leaves
// most of the offset (-11 -> -9 mm, 60 s), the others' steps growing in their place.
//
// The world is always the whole scenario's, as `liosam simulate` records it; --from and
// --duration only choose the scans registered (a shorter ScenarioOptions::duration would
// build another world, placing objects along the shorter path).
//
// --chain: once the map holds `--keyframes` keyframes at their true poses, the next ones are
// placed at the registered poses instead, each scan starting from the last registered pose
// moved by the true motion: a lidar-only odometry with exact de-skew and exact prediction.
// It then also prints the rms change of the heading error from scan to scan and how far the
// chain drifted, to tell registration's own drift from the estimator's. --imu-deskew
// de-skews with IMU samples (exact, or with the IMU's white noise) integrated from the true
// state, as the odometry does. --drop-*-on removes the scan's features on one kind of
// surface (ground, building, wall, car, pole, trunk, foliage) before registration and map.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <tuple>

#include <CLI/CLI.hpp>

#include "liosam/frontend/front_end.hpp"
#include "liosam/frontend/sim_feature_truth.hpp"
#include "liosam/registration/bias_benchmark_support.hpp"
#include "liosam/registration/local_map.hpp"
#include "liosam/registration/residuals.hpp"
#include "liosam/registration/scan_matcher.hpp"
#include "liosam/sim/lidar_simulator.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace {

using namespace liosam;
using namespace liosam::registration::bench;
using frontend::test::Site;

/// One row of the attribution: feature kind, site, behind the sensor.
using Group = std::tuple<bool, Site, bool>;

struct GroupSums {
  long matches = 0;
  double step_along = 0.0;          // m, summed over scans
  double step_heading = 0.0;        // rad about the world's up, summed over scans
  double residual_to_sensor = 0.0;  // m, summed over matches
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Registration bias against a map built at the true poses (simulator)");
  sim::ScenarioOptions options;
  options.name = "park";
  double until = 60.0;
  int keyframes = 25;
  double from = 0.0;
  bool chain = false, imu_deskew = false, noisy_imu = false;
  std::string drop_edges, drop_planes, trace_file;
  double edge_leaf = 0.0, plane_leaf = 0.0, scan_plane_leaf = 0.0;
  app.add_option("--scenario", options.name, "simulator scenario");
  app.add_option("--from", from, "seconds of the recording before the map starts")->check(CLI::NonNegativeNumber);
  app.add_option("--duration", until,
                 "seconds of the recording registered up to (0: all); the world is always the whole "
                 "scenario's, as in its recording");
  app.add_option("--keyframes", keyframes, "keyframes in the local map")->check(CLI::PositiveNumber);
  app.add_flag("--chain", chain, "keyframes at the registered poses (lidar-only odometry)");
  app.add_flag("--imu-deskew", imu_deskew, "de-skew with IMU samples integrated from the true state");
  app.add_flag("--noisy-imu", noisy_imu, "with --imu-deskew: the IMU's white noise");
  app.add_flag("--noise-free", options.noise_free, "exact ranges");
  app.add_option("--drop-edges-on", drop_edges, "remove the scan's edges on this surface");
  app.add_option("--drop-planes-on", drop_planes, "remove the scan's planar points on this surface");
  app.add_option("--edge-leaf", edge_leaf, "map edge leaf, m (default: the scenario's config)");
  app.add_option("--plane-leaf", plane_leaf, "map plane leaf, m");
  app.add_option("--scan-plane-leaf", scan_plane_leaf, "scan plane downsampling leaf, m");
  app.add_option("--trace", trace_file, "per registered scan: t, offsets (mm), heading error (mrad), matches, iterations, edges, fitness (m)");
  CLI11_PARSE(app, argc, argv);
  const std::optional<Site> edge_site = drop_edges.empty() ? std::nullopt : siteNamed(drop_edges);
  const std::optional<Site> plane_site = drop_planes.empty() ? std::nullopt : siteNamed(drop_planes);
  if ((!drop_edges.empty() && !edge_site) || (!drop_planes.empty() && !plane_site)) {
    std::fprintf(stderr, "unknown surface (ground, building, wall, car, pole, trunk, foliage)\n");
    return 2;
  }
  std::ofstream trace;
  if (!trace_file.empty()) {
    trace.open(trace_file);
    if (!trace) {
      std::fprintf(stderr, "cannot write %s\n", trace_file.c_str());
      return 2;
    }
    trace << "# t along_mm across_mm up_mm heading_mrad edges_matched planes_matched iterations edges fitness_m\n";
  }

  const sim::Scenario sc = sim::makeScenario(options);
  Config config = parseConfig(sim::paramsYaml(sc), "simulated " + options.name);
  if (edge_leaf > 0.0) config.features.mapping_corner_leaf = edge_leaf;
  if (plane_leaf > 0.0) config.features.mapping_surf_leaf = plane_leaf;
  if (scan_plane_leaf > 0.0) config.features.odometry_surf_leaf = scan_plane_leaf;
  const frontend::test::WorldTruth truth(sc.world);
  registration::LocalMap map(registration::localMapParamsFrom(config));
  registration::MatcherParams matcher = registration::matcherParamsFrom(config);
  matcher.degeneracy_threshold = 0.0;  // as the odometry: every direction solved
  sim::ScanOptions scan_options;
  scan_options.noise = !options.noise_free;
  scan_options.seed = options.seed;
  DeskewSource deskew(sc, imu_deskew, noisy_imu, from, options.seed);

  std::deque<int> in_map;
  int next_id = 0;
  Vec3 last_keyframe = Vec3::Constant(1e300);
  Vec3 offset_sum = Vec3::Zero(), offset_squares = Vec3::Zero();
  double heading_sum = 0.0, heading_squares = 0.0;
  int registered = 0;
  // --chain: the registered pose * the true pose^-1 (a world-frame error), its position
  // part, the heading error's scan-to-scan changes, and the path.
  Pose chain_error = Pose::Identity();
  Vec3 chain_offset = Vec3::Zero();
  std::optional<double> last_heading_error;
  double heading_change_squares = 0.0, path = 0.0;
  int heading_changes = 0;
  std::optional<Vec3> last_sensor;
  std::map<Group, GroupSums> groups;
  struct {
    long matches = 0;
    double outward = 0.0, outward_squares = 0.0, line_to_surface = 0.0;  // m, m^2, m
    long left = 0;
    double left_outward = 0.0, left_heading = 0.0, right_heading = 0.0;
  } cylinder_edges;
  const double period = sc.lidar.period();
  const double length = sc.end_time - sc.start_time;
  const int scans = static_cast<int>((until > 0.0 ? std::min(until, length) : length) / period) - 1;
  for (int k = std::max(1, static_cast<int>(from / period)); k < scans; ++k) {
    const double t = sc.start_time + k * period;
    const LidarScan scan = sim::simulateScan(sc.world, sc.trajectory, sc.T_imu_lidar, sc.lidar, t, k, scan_options);
    frontend::FrontEndResult fe = frontend::processScan(scan, deskew.poses(t - 0.02, t + period + 0.02),
                                                        sc.T_imu_lidar, config, std::nullopt);
    const Pose T_true = sc.trajectory.pose(fe.scan_end_time) * sc.T_imu_lidar;
    if (edge_site) dropSite(fe.features.edges, *edge_site, T_true, truth);
    if (plane_site) dropSite(fe.features.planes, *plane_site, T_true, truth);
    if (last_sensor) path += (T_true.translation() - *last_sensor).norm();
    last_sensor = T_true.translation();
    const Pose T_wl = chain_error * T_true;  // where registration starts: the truth unless --chain
    const Vec3 sensor = T_wl.translation();
    const Vec3 velocity = sc.trajectory.velocity(fe.scan_end_time);
    Pose T_keyframe = T_wl;
    if (velocity.norm() > 0.5 && !in_map.empty()) {
      const TravelFrame frame(velocity);
      const auto reg = registration::registerScan(map, fe.features.edges, fe.features.planes, T_wl, matcher);
      const Vec3 d = reg.T_world_lidar.translation() - sensor;
      const Vec3 offset(d.dot(frame.along), d.dot(frame.across), d.dot(frame.up));
      offset_sum += offset;
      offset_squares += offset.cwiseProduct(offset);
      const double heading = headingChange(reg.T_world_lidar.linear(), T_wl.linear());
      const double heading_error = headingChange(reg.T_world_lidar.linear(), T_true.linear());
      heading_sum += heading;
      heading_squares += heading * heading;
      ++registered;
      if (chain && static_cast<int>(in_map.size()) >= keyframes) {
        chain_error = reg.T_world_lidar * T_true.inverse();
        chain_offset = reg.T_world_lidar.translation() - T_true.translation();
        T_keyframe = reg.T_world_lidar;
        if (last_heading_error) {
          heading_change_squares += std::pow(heading_error - *last_heading_error, 2);
          ++heading_changes;
        }
        last_heading_error = heading_error;
      }
      if (trace) {
        trace << fe.scan_end_time - sc.start_time << ' ' << 1e3 * offset.x() << ' ' << 1e3 * offset.y() << ' '
              << 1e3 * offset.z() << ' ' << 1e3 * heading_error << ' ' << reg.edge_correspondences << ' '
              << reg.plane_correspondences << ' ' << reg.iterations << ' ' << fe.features.edges.size() << ' ' << reg.fitness << '\n';
      }
      // The first Gauss-Newton step at the start pose, point by point.
      registration::Associator associator(map, fe.features.edges, fe.features.planes, matcher.association);
      const registration::Correspondences c = associator.associate(T_wl);
      const auto ne = registration::buildNormalEquations(c, T_wl, false);
      const registration::Matrix6d H_inverse = ne.H.inverse();
      const Eigen::Matrix3d R = T_wl.linear();
      // Adds one match to its group; returns its part of the step in heading.
      auto add = [&](bool plane, const Vec3& p, const registration::Vector6d& Jtr, double to_sensor) {
        GroupSums& g = groups[{plane, truth.at(p, 0.1).site, (p - sensor).dot(frame.along) < 0.0}];
        ++g.matches;
        const registration::Vector6d step = -H_inverse * Jtr;
        const double step_heading = Vec3::UnitZ().dot(R * step.tail<3>());  // right perturbation R Exp(dtheta)
        g.step_along += step.head<3>().dot(frame.along);
        g.step_heading += step_heading;
        g.residual_to_sensor += to_sensor;
        return step_heading;
      };
      for (const auto& line : c.lines) {
        registration::Matrix36d J;
        const Vec3 r = registration::lineResidual(line, R, T_wl.translation(), line.point_lidar, &J);
        const Vec3 p = T_wl * line.point_lidar;
        // r = u x (p - a), so the part of p - a perpendicular to the line is r x u.
        const Vec3 from_line = r.cross(line.direction);
        const double step_heading =
            add(false, p, line.weight * J.transpose() * r, from_line.dot((sensor - p).normalized()));
        if (const auto o = cylinderEdgeOffset(sc.world, sensor, p, from_line)) {
          ++cylinder_edges.matches;
          cylinder_edges.outward += o->outward;
          cylinder_edges.outward_squares += o->outward * o->outward;
          cylinder_edges.line_to_surface += o->line_to_surface;
          if (o->left_silhouette) {
            ++cylinder_edges.left;
            cylinder_edges.left_outward += o->outward;
            cylinder_edges.left_heading += step_heading;
          } else {
            cylinder_edges.right_heading += step_heading;
          }
        }
      }
      for (const auto& plane : c.planes) {
        registration::Matrix16d J;
        const double r = registration::planeResidual(plane, R, T_wl.translation(), plane.point_lidar, &J);
        const bool sensor_in_front = plane.normal.dot(sensor) + plane.offset > 0.0;
        add(true, T_wl * plane.point_lidar, plane.weight * r * J.transpose(), sensor_in_front ? r : -r);
      }
    }
    if ((sensor - last_keyframe).norm() >= config.mapping.keyframe_dist) {
      map.addKeyframe(next_id, registration::transformCloud(fe.features.edges, T_keyframe),
                      registration::transformCloud(fe.features.planes, T_keyframe));
      in_map.push_back(next_id++);
      last_keyframe = sensor;
      if (static_cast<int>(in_map.size()) > keyframes) {
        map.removeKeyframe(in_map.front());
        in_map.pop_front();
      }
    }
  }
  if (registered == 0) {
    std::fprintf(stderr, "no scan registered while moving (duration too short?)\n");
    return 1;
  }
  const Vec3 mean = offset_sum / registered;
  const Vec3 rms = (offset_squares / registered).cwiseSqrt();
  std::printf("%s, %d scans registered from %s (map: %d keyframes, leaves %.2f / %.2f m, scan planes %.2f m%s%s)\n\n",
              options.name.c_str(), registered, chain ? "the chain" : "the truth", keyframes,
              config.features.mapping_corner_leaf, config.features.mapping_surf_leaf,
              config.features.odometry_surf_leaf, options.noise_free ? ", noise-free" : "",
              imu_deskew ? (noisy_imu ? ", de-skewed from a noisy IMU" : ", de-skewed from an exact IMU") : "");
  std::printf("| offset | along travel, mm | across, mm | up, mm | heading, mrad |\n|---|---|---|---|---|\n");
  std::printf("| mean | %+.2f | %+.2f | %+.2f | %+.3f |\n", 1e3 * mean.x(), 1e3 * mean.y(), 1e3 * mean.z(),
              1e3 * heading_sum / registered);
  std::printf("| rms | %.2f | %.2f | %.2f | %.3f |\n\n", 1e3 * rms.x(), 1e3 * rms.y(), 1e3 * rms.z(),
              1e3 * std::sqrt(heading_squares / registered));
  if (chain && heading_changes > 0) {
    std::printf("chain over %.0f m: drift %.3f m (up %+.3f m), heading %+.3f mrad; heading error change "
                "from scan to scan %.3f mrad rms\n\n",
                path, chain_offset.norm(), chain_offset.z(), 1e3 * headingChange(chain_error.linear(), Mat3::Identity()),
                1e3 * std::sqrt(heading_change_squares / heading_changes));
  }
  std::printf("| feature | on | where | matches per scan | step along travel, mm per scan | step in heading, mrad per scan | mean residual toward the sensor, mm |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (const auto& [group, g] : groups) {
    const auto& [plane, site, behind] = group;
    std::printf("| %s | %s | %s | %.1f | %+.2f | %+.3f | %+.1f |\n", plane ? "plane" : "edge",
                frontend::test::toString(site), behind ? "behind" : "ahead",
                static_cast<double>(g.matches) / registered, 1e3 * g.step_along / registered,
                1e3 * g.step_heading / registered, 1e3 * g.residual_to_sensor / static_cast<double>(g.matches));
  }
  if (cylinder_edges.matches > 0) {
    const double n = static_cast<double>(cylinder_edges.matches);
    std::printf("\nedge matches on trunks and poles: %.1f per scan; the scan's point lies %+.1f mm (rms %.1f) "
                "outward of the map line across the line of sight, the line %+.1f mm from the surface "
                "(negative: inside)\n",
                n / registered, 1e3 * cylinder_edges.outward / n, 1e3 * std::sqrt(cylinder_edges.outward_squares / n),
                1e3 * cylinder_edges.line_to_surface / n);
    const double nl = static_cast<double>(cylinder_edges.left), nr = n - nl;
    const auto mm = [](double sum, double count) { return count > 0.0 ? 1e3 * sum / count : 0.0; };
    std::printf("left silhouettes %.1f per scan (outward %+.1f mm, heading step %+.3f mrad per scan), "
                "right %.1f (outward %+.1f mm, %+.3f mrad)\n",
                nl / registered, mm(cylinder_edges.left_outward, nl), 1e3 * cylinder_edges.left_heading / registered,
                nr / registered, mm(cylinder_edges.outward - cylinder_edges.left_outward, nr),
                1e3 * cylinder_edges.right_heading / registered);
  }
  return 0;
}
