#pragma once
// Innovation gate of GPS fixes against the graph's estimate, once the ENU frame is aligned to
// the map (global_graph.hpp). A fix z (ENU) is compared with the estimate's prediction of it,
// q = Rz(yaw)^T (p_map - t) (gps_factor.hpp), by the squared Mahalanobis distance
//   d2 = (z - q)^T S^-1 (z - q)   over the rows the GPS factor uses (2, or 3 with elevation),
//   S  = fix covariance
//      + the keyframe's position covariance (covariance_tracker.hpp, rotated into ENU)
//      + (drift_per_metre * path since the last GPS factor)^2 I: the tracker's covariance is
//        a random walk, the odometry's real drift is mostly systematic (a yaw or scale error
//        grows linearly or faster with distance), so after a long outage this keeps the gate
//        open for the first good fixes;
//      + the alignment's own uncertainty (GpsAlignmentInformation) at z;
//      + (accel * dt^2 / 2)^2 I when the estimate is extrapolated dt past the newest keyframe.
// and rejected beyond the chi-square bound. Each of the two fixes a keyframe's position is
// interpolated from is gated at its own time: a 50 m multipath fix between two good 1 Hz
// fixes moves the keyframes around it by a fraction of 50 m, which a gate on the
// interpolated position alone would let through.
//
// The gate must not lock the GPS out when it is the estimate that is wrong (a drift beyond
// the allowance): once fixes rejected one after another agree with each other
// (RejectionStreak) over reopen_distance metres and reopen_time seconds (a multipath error
// lasts seconds and moves with the satellites, not with the path), the gate lets every fix
// through until one agrees with the estimate again (the robust kernel of the GPS factors
// then pulls the estimate over in a few solves).
#include <optional>

#include <Eigen/Core>

#include "liosam/core/types.hpp"

namespace liosam::graph {

struct GpsGateParams {
  bool enable = true;
  double chi2_2d = 13.82;  // 99.9 % quantile of chi-square, 2 DoF (horizontal residual)
  double chi2_3d = 16.27;  // 99.9 %, 3 DoF (useGpsElevation)
  double drift_per_metre = 0.02;  // m of odometry drift allowed per m travelled without GPS
  double accel = 2.0;  // m/s^2 not modelled by the constant-velocity extrapolation
  double reopen_distance = 30.0;  // m and
  double reopen_time = 10.0;      // s of consistently rejected fixes that reopen the gate
};

/// Consecutive rejected fixes that agree with each other: each one's innovation differs from
/// the previous one's by less than the chi-square bound with both fixes' covariances and the
/// drift allowance over the path between them (else the streak restarts at the newer one).
class RejectionStreak {
 public:
  /// Records a rejected fix (innovation and covariance in ENU, at time t and path length
  /// `path`); true when the gate is open: the streak covered the reopen distance and time
  /// now or before, and no fix has agreed with the estimate since.
  bool reject(const Vec3& innovation, const Mat3& covariance, double t, double path,
              const GpsGateParams& params, int rows);
  /// A fix that agrees with the estimate ends the streak and closes the gate.
  void reset() {
    first_.reset();
    open_ = false;
  }
  bool open() const { return open_; }

 private:
  struct Entry {
    Vec3 innovation;
    Mat3 covariance;
    double t, path;
  };
  std::optional<Entry> first_;  // of the streak
  Entry last_{};                // the previous rejected fix
  bool open_ = false;
};

/// The information about the alignment (yaw, and u = Rz(yaw)^T t, the map origin in ENU)
/// that the GPS factors carry, each taken with the map position as known: J^T C^-1 J with
/// J = d q / d(yaw, u) = [(q_y, -q_x, 0)^T, -I]. Parametrized by u, J does not depend on the
/// yaw itself, so the sum can be kept as factors are added.
class GpsAlignmentInformation {
 public:
  explicit GpsAlignmentInformation(bool use_elevation);
  void add(const Vec3& p_enu, const Mat3& covariance);
  /// Covariance (ENU) of the prediction of a fix at p_enu due to the alignment's
  /// uncertainty; infinite while the alignment is not determined (fewer than 2 distinct fixes).
  Mat3 predictionCovariance(const Vec3& p_enu) const;

 private:
  int rows() const { return use_elevation_ ? 3 : 2; }
  bool use_elevation_;
  Eigen::Matrix4d information_ = Eigen::Matrix4d::Zero();  // (yaw, ux, uy, uz)
};

/// Squared Mahalanobis distance of `innovation` with `covariance` over the first `rows` rows;
/// 0 when that block is not finite (an undetermined alignment: nothing to judge by),
/// infinite when it is not positive definite.
double mahalanobis2(const Vec3& innovation, const Mat3& covariance, int rows);

/// The gate's S without the fix's and the keyframe's covariance (see the header comment):
/// drift allowance after `path_since_gps` metres and extrapolation over `extrapolated_s`.
Mat3 gateAllowance(const GpsGateParams& params, double path_since_gps, double extrapolated_s);

}  // namespace liosam::graph
