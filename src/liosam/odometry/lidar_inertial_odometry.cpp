#include "liosam/odometry/lidar_inertial_odometry.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>

#include <spdlog/spdlog.h>
#include <tbb/task_group.h>

#include "liosam/imu/imu_noise.hpp"
#include "liosam/imu/initialization.hpp"
#include "liosam/imu/propagation.hpp"
#include "liosam/odometry/imu_gap_bridge.hpp"
#include "liosam/registration/voxel_downsample.hpp"

namespace liosam::odometry {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// The lidar factor weighs the scan-to-map residuals as independent, each with the range
/// noise of a VLP-16-class lidar (2 cm; datasheet +-3 cm; the simulator's 2 cm). The
/// registration's information is computed with MatcherParams::point_sigma (5 cm), hence
/// the factor information = registration information * (5 cm / 2 cm)^2. Measured against
/// the former 0.01 (end-to-end m, simulator, LIO-odom): park 120 s 9.33 -> 0.92, campus
/// 120 s 0.36 -> 0.17, drive 180 s 4.81 -> 0.88, walking 555 s 0.78 -> 0.20; rotation ATE
/// 0.030 -> 0.029 m. Scales 1, 3, 10 and 30 lie on the same monotone curve (30: park 0.73,
/// drive 0.72, walking 0.15, campus 0.18); 2 cm is the physical value, not the best fit.
constexpr double kLidarPointSigma = 0.02;
/// The keyframe graph's between factors (graph/information.hpp) were calibrated with the
/// former window weighting, 0.01 x the registration information; they keep it.
constexpr double kKeyframeInformationScale = 0.01;
/// Translation information per correspondence (residual units) below which a direction
/// counts as not measured (registration/degeneracy.hpp: normal-fit noise gives 0.002-0.01).
constexpr double kWeakTranslationPerCorrespondence = 0.01;
/// Fully measured scans (10 s at 10 Hz) before a direction is left to the IMU: before the
/// biases are estimated, the IMU alone drifts (the corridor's start: 0.11 m in 4 s).
constexpr std::size_t kScansBeforeImuCarries = 100;
/// After a held scan, the weak-translation threshold is this many times higher (hysteresis).
/// In the corridor single scans crossed 0.01 and, measured at full weight, locked onto the
/// last keyframe: velocity jumps of 0.3-1 m/s and accelerometer-bias jumps (the park's trail,
/// 0.05-0.08, is far above 0.02).
constexpr double kReleaseMargin = 2.0;
/// The plane test while a translation is held (registration::MatcherParams::held_association).
/// There pitch, roll and height are measured only against the chain of keyframes, and a
/// plane fitted across a floor-wall junction (LIO-SAM's test admits 5 neighbours up to 0.2 m
/// off the plane) biases them; the bias accumulates from keyframe to keyframe with nothing to
/// correct it (gravity leaks along the axis the IMU carries). Measured with a lidar-only
/// chain probe in the simulated corridor (scans de-skewed and the axis placed at ground truth,
/// keyframes at the registered poses; no IMU): after 75 m of corridor pitch -0.139 deg and
/// height +0.19 m with LIO-SAM's test, -0.014 deg and +0.026 m with this one (8 neighbours
/// within 0.04 m, 2 x the lidar's 2 cm range noise; middle PCA eigenvalue >= 0.3 x the largest,
/// was 0.05, which rejects neighbours strung along the junction). In the registration test
/// corridor it leaves 1 of 99 planes with a normal between the floor's and the walls'.
constexpr double kHeldPlaneMaxDeviation = 0.04;
constexpr double kHeldPlaneMinSpread = 0.3;
constexpr int kHeldPlaneNeighbors = 8;
/// The registration stops when a step is below LIO-SAM's convergence test (0.05 cm and
/// 0.05 deg; MatcherParams' defaults, 1e-4 m and 1e-4 rad, are kept for loop verification).
/// Measured against the defaults (LIO-SAM-style LIO-odom, simulator): Gauss-Newton
/// iterations per scan campus 3.02 -> 2.15, drive 3.70 -> 2.54, park (600 s) 10.3 -> 6.3;
/// ATE / end-to-end campus 0.0685 / 0.0611 -> 0.0696 / 0.0621 m, drive 0.2105 / 0.1639 ->
/// 0.2097 / 0.1653, park 600 s 0.906 / 3.10 -> 0.827 / 3.19: the last 0.4 mm of a step is
/// below the scan's own noise.
constexpr double kTranslationTolerance = 5e-4;   // m
constexpr double kRotationTolerance = 8.7e-4;    // rad
/// LIO-SAM's eigenvalue threshold on the registration's normal matrix.
constexpr double kDegeneracyThreshold = 100.0;
/// A solved state this far (m) from its own IMU prediction is a failure.
constexpr double kMaxJump = 2.0;
/// IMU history kept behind the newest state (s), and needed before the first scan.
constexpr double kImuHistory = 2.0;
constexpr double kImuBeforeFirstScan = 1.0;
/// An unregistered scan this far (m) from the newest keyframe restarts the map (finishScan):
/// beyond the local map's reach of a VLP-16 scan, well past any keyframe spacing.
constexpr double kReseedDistance = 10.0;

WindowParams windowParamsFrom(const MappingConfig& mapping) {
  WindowParams params;
  params.size = mapping.window_size;
  params.estimate_tilt = mapping.estimate_gravity;
  return params;
}

Matrix15d restartCovariance() {
  Vector15d sigma;
  sigma << Vec3::Constant(0.1), Vec3::Constant(0.05), Vec3::Constant(2.0), Vec3::Constant(0.1),
      Vec3::Constant(0.01);
  return sigma.cwiseAbs2().asDiagonal();
}

}  // namespace

LidarInertialOdometry::LidarInertialOdometry(const Config& config)
    : config_(config),
      noise_(imu::noiseFromConfig(config.imu)),
      imu_(config.imu),
      window_(windowParamsFrom(config.mapping), imu::gravityVector(config.imu.gravity),
              config.extrinsic.T_imu_lidar),
      local_map_(registration::localMapParamsFrom(config)),
      sub_keyframes_(registration::subKeyframeParamsFrom(config)),
      matcher_(registration::matcherParamsFrom(config)) {
  matcher_.degeneracy_threshold = 0.0;  // soft handling of degeneracy, see processScan
  matcher_.translation_tolerance = kTranslationTolerance;
  matcher_.rotation_tolerance = kRotationTolerance;
  matcher_.weak_translation_per_correspondence = kWeakTranslationPerCorrespondence;
  registration::AssociationParams held = matcher_.association;
  held.plane_max_deviation = kHeldPlaneMaxDeviation;
  held.plane_min_spread = kHeldPlaneMinSpread;
  held.neighbors = kHeldPlaneNeighbors;
  matcher_.held_association = held;
  selector_.distance = config.mapping.keyframe_dist;
  selector_.angle = config.mapping.keyframe_angle;
}

void LidarInertialOdometry::addImu(const ImuSample& sample) { imu_.push(sample); }

void LidarInertialOdometry::addScan(const LidarScan& scan) {
  pending_.push_back(frontend::prepareScan(scan, config_));
}

void LidarInertialOdometry::addScan(frontend::PreparedScan scan) {
  pending_.push_back(std::move(scan));
}

std::vector<ScanResult> LidarInertialOdometry::process(bool flush) {
  std::vector<ScanResult> results;
  while (!pending_.empty()) {
    if (!flush && (imu_.empty() || imu_.backTime() < pending_.front().sweep_end)) break;
    const frontend::PreparedScan next = std::move(pending_.front());
    pending_.pop_front();
    if (auto r = processScan(next)) results.push_back(std::move(*r));
  }
  return results;
}

std::optional<ScanResult> LidarInertialOdometry::initialize(const frontend::PreparedScan& scan) {
  const double scan_end = scan.sweep_end;
  if (imu_.empty() || imu_.frontTime() > scan.stamp - kImuBeforeFirstScan || imu_.backTime() < scan_end) {
    ++counters_.waiting_for_imu;
    return std::nullopt;
  }
  imu::InitializationOptions options;
  options.use_orientation_yaw = config_.gps.use_imu_heading_initialization;
  const imu::InitialState init =
      imu::initializeState(imu_, scan.stamp, config_.imu, config_.extrinsic, options);
  const imu::NavState& x0 = init.state;
  const Trajectory poses = imu::posesBetween(x0, imu_, scan.stamp, scan_end, window_.gravity());
  const frontend::FrontEndResult fe =
      frontend::completeScan(scan, poses, config_.extrinsic.T_imu_lidar, config_, std::nullopt);
  const imu::NavState x_end = imu::propagate(x0, imu_, std::max(fe.scan_end_time, x0.t), window_.gravity());
  Matrix15d covariance = Matrix15d::Zero();
  covariance.topLeftCorner<6, 6>() = init.pose_covariance;
  covariance.bottomRightCorner<9, 9>() = init.speed_bias_covariance;
  window_.reset(x_end, covariance);

  ScanResult result;
  result.stamp = scan.stamp;
  result.T_world_imu_at_stamp = x0.pose();
  result.state = x_end;
  result.gravity = window_.gravity();
  result.status = ScanStatus::Initialized;
  result.frontend = fe.stats;
  selector_.accept(x_end.pose() * config_.extrinsic.T_imu_lidar);
  addKeyframe(result, fe.features, Matrix6d::Zero());
  last_lidar_pose_ = StampedPose{x_end.t, x_end.pose()};
  spdlog::info("initialized at t={:.3f} from {} IMU samples ({} start{})", scan.stamp,
               init.samples_used, init.static_start ? "static" : "moving",
               init.used_orientation ? ", 9-axis orientation" : "");
  return result;
}

std::optional<ScanResult> LidarInertialOdometry::processScan(const frontend::PreparedScan& scan) {
  const auto start = Clock::now();
  const double scan_end = scan.sweep_end;
  if (!initialized()) {
    auto result = initialize(scan);
    if (result) {
      ++counters_.scans;
      result->timings.total_ms = scan.prepare_ms + msSince(start);
    }
    return result;
  }
  ScanResult result;
  result.stamp = scan.stamp;
  const imu::NavState prev = window_.newest();
  const Pose& T_il = config_.extrinsic.T_imu_lidar;

  // 1. IMU prediction over the scan and de-skew into the scan-end frame.
  auto t0 = Clock::now();
  const double deskew_from = std::max(scan.stamp, prev.t);
  const double imu_gap = imu_.longestSpacing(prev.t, std::max(scan_end, prev.t));
  const bool across_gap = imu_gap > kMaxInterpolatedImuGap;
  const bool previous_across_gap = std::exchange(last_scan_across_gap_, across_gap);
  const Trajectory poses =
      across_gap ? Trajectory{}
                 : imu::posesBetween(prev, imu_, deskew_from, std::max(scan_end, deskew_from), window_.gravity());
  std::optional<frontend::ConstantVelocity> fallback;
  if (previous_lidar_pose_ && last_lidar_pose_)
    fallback = frontend::constantVelocityFromPoses(*previous_lidar_pose_, *last_lidar_pose_);
  const frontend::FrontEndResult fe = frontend::completeScan(scan, poses, T_il, config_, fallback);
  if (fe.stats.deskew == frontend::DeskewSource::ConstantVelocity) ++counters_.constant_velocity_deskew;
  result.frontend = fe.stats;
  result.timings.frontend_ms = scan.prepare_ms + msSince(t0);

  const double t_end = std::max(fe.scan_end_time, prev.t + 1e-3);
  std::shared_ptr<imu::Preintegration> preintegration;
  if (!across_gap) {
    preintegration = std::make_shared<imu::Preintegration>(imu_.samplesCovering(prev.t, t_end),
                                                           prev.t, t_end, prev.bias, noise_);
  }
  const imu::NavState predicted = across_gap
                                      ? constantVelocityPrediction(prev, fallback, t_end)
                                      : preintegration->predict(prev, window_.gravity());

  // 2. Scan-to-map registration from the IMU prediction.
  t0 = Clock::now();
  registration::MatcherParams matcher = matcher_;
  matcher.hold_weak_translation = fully_measured_scans_ >= kScansBeforeImuCarries;
  // Hysteresis: after a held scan the axis counts as measured again only with a margin, so
  // scans whose information merely flickers above the threshold do not lock onto keyframes.
  if (last_scan_held_) matcher.weak_translation_per_correspondence *= kReleaseMargin;
  result.registration = registration::registerScan(local_map_, fe.features.edges, fe.features.planes,
                                                   predicted.pose() * T_il, matcher);
  result.timings.registration_ms = msSince(t0);
  const auto& reg = result.registration;
  const int matched = reg.edge_correspondences + reg.plane_correspondences;
  std::optional<LidarMeasurement> lidar;
  // LIO-SAM skips a scan unless it has both enough edges and enough planes; here either
  // kind suffices, since the estimator weighs the scan by its information: a corridor's
  // scans have ~5 edges and ~700 plane matches, and skipping them left the IMU alone for
  // minutes (the simulator's full corridor diverged by a kilometre).
  if (matched >= matcher_.min_correspondences && reg.iterations > 0 && enoughFeatures(fe.features)) {
    const double factor_scale = std::pow(matcher_.point_sigma / kLidarPointSigma, 2);
    last_scan_held_ = reg.weak_translation.any() && matcher.hold_weak_translation;
    if (last_scan_held_) {
      ++counters_.unconstrained_translation;
      spdlog::debug("t={:.3f}: {} translation direction(s) not measured by the scan; the IMU carries them",
                    scan.stamp, reg.weak_translation.count);
      result.lidar_information = registration::marginalizeWeakTranslation(reg.information, reg.weak_translation);
    } else {
      result.lidar_information = reg.information;
    }
    if (!reg.weak_translation.any()) ++fully_measured_scans_;
    lidar = LidarMeasurement{reg.T_world_lidar, factor_scale * result.lidar_information};
    // Degeneracy (Zhang et al. 2016, LIO-SAM's threshold on the normal matrix): reported and
    // counted. The estimator weighs every direction by the registration's information, so
    // along weak directions the IMU prediction dominates by itself. Only translations that
    // the scan does not measure at all (registration::findWeakTranslation) are held at the
    // prediction and marginalized out of the factor, once the IMU is calibrated; the
    // keyframe keeps the registration's information for the graph, whose between factors
    // are calibrated on it.
    const registration::Degeneracy weak = registration::analyzeDegeneracy(
        reg.information * (matcher_.point_sigma * matcher_.point_sigma), kDegeneracyThreshold);
    result.degenerate = weak.degenerate();
    if (result.degenerate) {
      ++counters_.degenerate;
      spdlog::debug("t={:.3f}: degenerate scan ({} weak directions), the IMU carries them",
                    scan.stamp, weak.count);
    }
  } else {
    ++counters_.imu_only;
    result.status = ScanStatus::ImuOnly;
    spdlog::warn("t={:.3f}: scan not registered ({} correspondences, {} edges, {} planes); IMU prediction used",
                 scan.stamp, matched, fe.features.edges.size(), fe.features.planes.size());
  }

  // 3. The tightly-coupled window; across an IMU gap it restarts at the registered pose.
  t0 = Clock::now();
  if (across_gap) {
    ++counters_.imu_gap_scans;
    const bool first_of_gap = !previous_across_gap;
    spdlog::log(first_of_gap ? spdlog::level::warn : spdlog::level::debug,
                "t={:.3f}: {:.2f} s without IMU samples; scans predicted at constant velocity "
                "until it is back{}",
                scan.stamp, imu_gap, lidar ? ", estimator restarted at each registered pose" : "");
    const imu::NavState bridged =
        lidar ? stateAtPose(prev, reg.T_world_lidar * T_il.inverse(), t_end) : predicted;
    window_.reset(bridged, restartCovariance(), lidar);
    result.state = bridged;
    result.T_world_imu_at_stamp = constantVelocityPrediction(bridged, fallback, scan.stamp).pose();
    result.timings.window_ms = msSince(t0);
    finishScan(result, fe.features, lidar);
    result.timings.total_ms = scan.prepare_ms + msSince(start);
    return result;
  }
  window_.add(predicted, preintegration, lidar);
  const SolveReport solve = window_.solve();
  imu::NavState state = window_.newest();
  const bool finite = state.p.allFinite() && state.v.allFinite() && state.q.coeffs().allFinite() &&
                      state.bias.acc.allFinite() && state.bias.gyr.allFinite();
  if (!solve.usable || !finite || (state.p - predicted.p).norm() > kMaxJump) {
    spdlog::warn("t={:.3f}: estimator failure ({}); re-initialized from the registration", scan.stamp,
                 !finite ? "non-finite state" : !solve.usable ? "solver failed" : "implausible jump");
    state = predicted;
    if (lidar) {
      const Pose T_wi = reg.T_world_lidar * T_il.inverse();
      state.q = Quat(T_wi.linear());
      state.p = T_wi.translation();
    }
    if (!state.p.allFinite() || !state.v.allFinite()) state = prev;
    restart(state, lidar);
    result.status = ScanStatus::Reinitialized;
  }
  result.state = state;
  result.timings.window_ms = msSince(t0);

  // The pose at the header stamp: the IMU motion from the stamp to the scan end, applied
  // backwards from the solved state.
  const Pose T_stamp_pred = poses.empty() ? predicted.pose() : poses.front().pose;
  result.T_world_imu_at_stamp = state.pose() * (predicted.pose().inverse() * T_stamp_pred);

  finishScan(result, fe.features, lidar);
  result.timings.total_ms = scan.prepare_ms + msSince(start);
  return result;
}

void LidarInertialOdometry::finishScan(ScanResult& result, const frontend::Features& features,
                                       const std::optional<LidarMeasurement>& lidar) {
  result.gravity = window_.gravity();
  // 4. Keyframe and local map.
  const auto t0 = Clock::now();
  const imu::NavState& state = result.state;
  const Pose T_wl = state.pose() * config_.extrinsic.T_imu_lidar;
  previous_lidar_pose_ = last_lidar_pose_;
  last_lidar_pose_ = StampedPose{state.t, state.pose()};
  if (lidar && selector_.isKeyframe(T_wl)) {
    selector_.accept(T_wl);
    addKeyframe(result, features, kKeyframeInformationScale * result.registration.information);
  } else if (result.status == ScanStatus::ImuOnly && enoughFeatures(features) &&
             selector_.isKeyframe(T_wl)) {
    // A scan with features that found nothing in the map, far from the last keyframe: the
    // map does not reach here (e.g. after a lidar outage at speed). It becomes a keyframe at
    // the IMU's pose, carrying no information, so the next scans register against it.
    const double from_keyframe =
        (T_wl.translation() - keyframes_.back().T_world_lidar.translation()).norm();
    if (from_keyframe > kReseedDistance) {
      spdlog::warn("t={:.3f}: {:.1f} m from the last keyframe and nothing in the map matched; "
                   "the map restarts from this scan at the IMU's pose",
                   result.stamp, from_keyframe);
      ++counters_.map_reseeds;
      selector_.accept(T_wl);
      addKeyframe(result, features, Matrix6d::Zero());
    }
  }
  result.timings.map_ms = msSince(t0);
  imu_.pruneBefore(state.t - kImuHistory);
  ++counters_.scans;
}

bool LidarInertialOdometry::enoughFeatures(const frontend::Features& features) const {
  return static_cast<int>(features.edges.size()) >= config_.features.edge_min_valid ||
         static_cast<int>(features.planes.size()) >= config_.features.surf_min_valid;
}

void LidarInertialOdometry::restart(const imu::NavState& state,
                                    const std::optional<LidarMeasurement>& lidar) {
  ++counters_.reinitializations;
  window_.reset(state, restartCovariance(), lidar);
}

void LidarInertialOdometry::addKeyframe(ScanResult& result, const frontend::Features& features,
                                        const Matrix6d& information) {
  Keyframe kf;
  kf.id = static_cast<int>(keyframes_.size());
  kf.t = result.state.t;
  kf.T_world_imu = result.state.pose();
  kf.T_world_lidar = kf.T_world_imu * config_.extrinsic.T_imu_lidar;
  kf.edges = features.edges;
  kf.planes = features.planes;
  kf.information = information;
  sub_keyframes_.add(kf.id, kf.T_world_lidar.translation());
  result.keyframe_id = kf.id;
  keyframes_.push_back(std::move(kf));
  ++counters_.keyframes;
  // The keyframe's downsampled full cloud (for the saved map and loop closure) is made on
  // the second core while this one puts the keyframe into the local map; the two share
  // nothing. Measured (LIO-odom, outputs md5-identical, interleaved pairs): drive 19.2-19.3x
  // -> 20.0-20.1x real time (map update 0.65 -> 0.43 ms per scan), walking unchanged.
  tbb::task_group downsampling;
  frontend::PointCloud& cloud = keyframes_.back().cloud;
  downsampling.run([&] { cloud = registration::voxelDownsample(features.cloud, config_.output.map_leaf); });
  updateLocalMap();
  downsampling.wait();
}

void LidarInertialOdometry::updateLocalMap() {
  const std::vector<int> wanted = sub_keyframes_.around(keyframes_.back().T_world_lidar.translation());
  const std::deque<int> present = local_map_.keyframeIds();
  for (int id : present) {
    if (!std::binary_search(wanted.begin(), wanted.end(), id)) local_map_.removeKeyframe(id);
  }
  for (int id : wanted) {
    if (local_map_.contains(id)) continue;
    const Keyframe& kf = keyframes_[static_cast<std::size_t>(id)];
    local_map_.addKeyframe(id, registration::transformCloud(kf.edges, kf.T_world_lidar),
                           registration::transformCloud(kf.planes, kf.T_world_lidar));
  }
}

void LidarInertialOdometry::correctKeyframes(const std::vector<Pose>& T_world_imu) {
  if (T_world_imu.size() != keyframes_.size() || keyframes_.empty()) return;
  const Pose correction = T_world_imu.back() * keyframes_.back().T_world_imu.inverse();
  sub_keyframes_.clear();
  for (std::size_t i = 0; i < keyframes_.size(); ++i) {
    Keyframe& kf = keyframes_[i];
    kf.T_world_imu = T_world_imu[i];
    kf.T_world_lidar = kf.T_world_imu * config_.extrinsic.T_imu_lidar;
    sub_keyframes_.add(kf.id, kf.T_world_lidar.translation());
  }
  local_map_.clear();
  updateLocalMap();
  selector_.accept(keyframes_.back().T_world_lidar);
  imu::NavState s = window_.newest();
  const Pose moved = correction * s.pose();
  s.q = Quat(moved.linear());
  s.p = moved.translation();
  s.v = correction.linear() * s.v;
  window_.reset(s, restartCovariance());
  last_lidar_pose_.reset();
  previous_lidar_pose_.reset();
}

frontend::PointCloud LidarInertialOdometry::takeKeyframeCloud(int id) {
  frontend::PointCloud cloud;
  cloud.swap(keyframes_.at(static_cast<std::size_t>(id)).cloud);
  return cloud;
}

}  // namespace liosam::odometry
