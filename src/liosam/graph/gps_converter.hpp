#pragma once
// GPS fixes -> positions in a local ENU frame, gated and interpolated to keyframe times, and
// the rule for when a fix becomes a graph factor (paper Sec. III-D).
//
//  - Geodetic fixes (NavSatFix) are converted with GeographicLib::LocalCartesian anchored at
//    the first accepted fix; Local fixes (nav_msgs/Odometry, e.g. from robot_localization)
//    are passed through. The first accepted kind fixes the frame: fixes of the other kind
//    are rejected (OtherKind), the two frames are unrelated.
//  - Gating on arrival: status NoFix, non-finite values, a negative/non-finite variance and
//    a horizontal variance above cov_threshold are rejected ("horizontal variance" is the
//    largest eigenvalue of the 2x2 horizontal block: max(xx, yy) for LIO-SAM's diagonal).
//    An all-zero covariance means "unknown" (ROS COVARIANCE_TYPE_UNKNOWN): it is replaced by
//    cov_threshold horizontally and 4 x cov_threshold vertically, the least certain fix we
//    accept; any other covariance has its eigenvalues floored at min_variance, so no fix
//    ever gets an infinite weight.
//  - Interpolation to a keyframe time t: linear between the fixes just before and just after
//    t, at most max_time_gap apart (NoNearbyFix otherwise: a hole in the fixes), unless the
//    two are further
//    apart than max_speed allows plus jump_sigmas of their noise (Jump). The covariance is
//    interpolated linearly too.
//  - Correlated errors: a fix becomes a factor with its covariance inflated by
//    correlationInflation() of the time since the previous GPS factor; the rule below and
//    the graph see that covariance (the innovation gate sees the fix's own).
//  - gpsFactorGate: a fix is added only when the estimate's horizontal position variance
//    exceeds min(the fix's, pose_cov_threshold) (EstimateConfident otherwise), and when it is
//    at least min_spacing from the last added fix (Spacing, LIO-SAM's 5 m).
//  - Innovation: the fix disagrees with the graph's estimate (gps_gate.hpp, global_graph.cpp).
#include <array>
#include <cstddef>
#include <deque>
#include <optional>
#include <string>
#include <utility>

#include <GeographicLib/LocalCartesian.hpp>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"

namespace liosam::graph {

struct GpsConverterParams {
  double cov_threshold = 2.0;       // m^2 (GpsConfig::cov_threshold)
  double pose_cov_threshold = 25.0;  // m^2 (GpsConfig::pose_cov_threshold)
  double min_variance = 1e-4;       // m^2, floor of every fix's covariance eigenvalues
  double max_time_gap = 1.2;        // s between the two fixes around a keyframe (1 Hz receivers)
  double max_speed = 50.0;          // m/s, jump test
  double jump_sigmas = 5.0;
  double min_spacing = 5.0;         // m between added fixes
  /// s, correlation time of the fixes' errors (multipath, atmosphere: GNSS errors are slow;
  /// the simulator's are 80 % a 30 s Gauss-Markov process); 0 = independent fixes.
  double correlation_time = 30.0;
};

GpsConverterParams gpsConverterParamsFrom(const Config& config);

/// Variance (m^2, each axis) for a fix whose message has no usable covariance (ROS
/// COVARIANCE_TYPE_UNKNOWN, zeros, non-finite values): gpsCovThreshold, the least certain fix
/// the gate accepts, as for an all-zero covariance above. Receivers that report no covariance
/// are thus used, at the lowest weight (LIO-SAM uses their fixes too, at 1 m^2).
inline double unknownFixVariance(const Config& config) { return config.gps.cov_threshold; }

enum class GpsRejection {
  NoFix, NonFinite, Covariance, OtherKind,   // on arrival
  NoNearbyFix, Jump,                          // interpolation to a keyframe
  EstimateConfident, Spacing,                 // gpsFactorGate
  Innovation,                                 // gps_gate.hpp (global_graph.cpp)
  Count
};
const char* toString(GpsRejection reason);

struct GpsCounters {
  std::size_t received = 0, accepted = 0, added = 0;
  std::array<std::size_t, static_cast<std::size_t>(GpsRejection::Count)> rejected{};
  std::size_t rejectedTotal() const;
  std::size_t& operator[](GpsRejection r) { return rejected[static_cast<std::size_t>(r)]; }
  std::size_t operator[](GpsRejection r) const { return rejected[static_cast<std::size_t>(r)]; }
  std::string summary() const;  // "added 12, rejected 40 (no fix near keyframe 30, ...)"
};

/// A fix in the local ENU frame.
struct LocalFix {
  double t = 0.0;
  Vec3 p_enu = Vec3::Zero();
  Mat3 covariance = Mat3::Identity();
};

class GpsConverter {
 public:
  explicit GpsConverter(const GpsConverterParams& params = {});

  /// Gates, converts and buffers a fix (kept sorted by time). False when rejected (counted).
  bool add(const GpsFix& fix);
  /// The position at time t, or nullopt with the reason (not counted: see count()).
  std::optional<LocalFix> interpolate(double t, GpsRejection* reason = nullptr) const;
  /// The two buffered fixes interpolate(t) uses (the same one twice when a fix is at t), or
  /// nullopt when there are none around t (the gap and jump tests are interpolate()'s).
  std::optional<std::pair<LocalFix, LocalFix>> around(double t) const;
  /// Time of the newest buffered fix (-inf when none).
  double newestTime() const;
  /// Drops the fixes older than t (no interpolation before t will be asked for).
  void pruneBefore(double t);

  void count(GpsRejection reason) { ++counters_[reason]; }
  void countAdded() { ++counters_.added; }
  const GpsCounters& counters() const { return counters_; }
  const GpsConverterParams& params() const { return params_; }
  bool anchored() const { return kind_.has_value(); }

 private:
  std::optional<Mat3> usableCovariance(const Mat3& covariance) const;

  GpsConverterParams params_;
  std::optional<GpsFix::Kind> kind_;
  GeographicLib::LocalCartesian enu_;
  std::deque<LocalFix> fixes_;
  GpsCounters counters_;
};

/// Factor by which a fix's covariance is inflated when it becomes a factor dt seconds after
/// the previous GPS factor: (1 + rho) / (1 - rho) with rho = exp(-|dt| / correlation_time),
/// the ratio of the variance of the mean of n samples of a first-order Gauss-Markov error to
/// that of n independent ones (large n). Consecutive factors with correlated errors then
/// carry the information of about one fix per correlation time, not one each: the graph no
/// longer follows the slow GPS error (LIO-GPS on the simulated drive: ATE 1.23 -> 0.44 m).
/// 1 when correlation_time is 0; |dt| is floored at correlation_time / 1000.
double correlationInflation(double dt, double correlation_time);

/// LIO-SAM/paper rule for turning an interpolated fix into a graph factor (see above).
/// `estimate_covariance` is the 3x3 position covariance of the keyframe estimate (any
/// horizontal rotation: only the eigenvalues of its horizontal block are used).
std::optional<GpsRejection> gpsFactorGate(const LocalFix& fix, const Mat3& estimate_covariance,
                                          const std::optional<Vec3>& last_added_enu,
                                          const GpsConverterParams& params);

}  // namespace liosam::graph
