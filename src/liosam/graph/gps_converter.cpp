#include "liosam/graph/gps_converter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>
#include <fmt/format.h>

namespace liosam::graph {
namespace {

double horizontalVariance(const Mat3& covariance) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(
      Eigen::Matrix2d(0.5 * (covariance.topLeftCorner<2, 2>() +
                             covariance.topLeftCorner<2, 2>().transpose())),
      Eigen::EigenvaluesOnly);
  return eig.eigenvalues()(1);
}

double largestVariance(const Mat3& covariance) {
  return Eigen::SelfAdjointEigenSolver<Mat3>(covariance, Eigen::EigenvaluesOnly).eigenvalues()(2);
}

}  // namespace

GpsConverterParams gpsConverterParamsFrom(const Config& config) {
  GpsConverterParams params;
  params.cov_threshold = config.gps.cov_threshold;
  params.pose_cov_threshold = config.gps.pose_cov_threshold;
  return params;
}

const char* toString(GpsRejection reason) {
  switch (reason) {
    case GpsRejection::NoFix: return "no fix";
    case GpsRejection::NonFinite: return "non-finite";
    case GpsRejection::Covariance: return "covariance too large";
    case GpsRejection::OtherKind: return "other fix kind";
    case GpsRejection::NoNearbyFix: return "no fix near keyframe";
    case GpsRejection::Jump: return "jump between fixes";
    case GpsRejection::EstimateConfident: return "estimate more certain";
    case GpsRejection::Spacing: return "closer than spacing";
    case GpsRejection::Innovation: return "disagrees with estimate";
    case GpsRejection::Count: break;
  }
  return "?";
}

std::size_t GpsCounters::rejectedTotal() const {
  std::size_t total = 0;
  for (std::size_t n : rejected) total += n;
  return total;
}

std::string GpsCounters::summary() const {
  std::string details;
  for (std::size_t i = 0; i < rejected.size(); ++i) {
    if (rejected[i] == 0) continue;
    if (!details.empty()) details += ", ";
    details += fmt::format("{} {}", toString(static_cast<GpsRejection>(i)), rejected[i]);
  }
  return fmt::format("received {}, added {}, rejected {}{}", received, added, rejectedTotal(),
                     details.empty() ? "" : " (" + details + ")");
}

GpsConverter::GpsConverter(const GpsConverterParams& params) : params_(params) {}

std::optional<Mat3> GpsConverter::usableCovariance(const Mat3& covariance) const {
  if (!covariance.allFinite() || (covariance.diagonal().array() < 0.0).any()) return std::nullopt;
  if (covariance.isZero(0.0)) {  // unknown
    return Vec3(params_.cov_threshold, params_.cov_threshold, 4.0 * params_.cov_threshold)
        .asDiagonal()
        .toDenseMatrix();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(Mat3(0.5 * (covariance + covariance.transpose())));
  const Vec3 values = eig.eigenvalues().cwiseMax(params_.min_variance);
  return Mat3(eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose());
}

bool GpsConverter::add(const GpsFix& fix) {
  ++counters_.received;
  auto reject = [&](GpsRejection r) {
    count(r);
    return false;
  };
  if (fix.status == GpsFix::Status::NoFix) return reject(GpsRejection::NoFix);
  if (!std::isfinite(fix.t) || !fix.value.allFinite()) return reject(GpsRejection::NonFinite);
  if (kind_ && *kind_ != fix.kind) return reject(GpsRejection::OtherKind);
  if (fix.kind == GpsFix::Kind::Geodetic &&
      (std::abs(fix.value.x()) > 90.0 || std::abs(fix.value.y()) > 180.0)) {
    return reject(GpsRejection::NonFinite);
  }
  const std::optional<Mat3> covariance = usableCovariance(fix.covariance);
  if (!covariance) return reject(GpsRejection::NonFinite);
  if (horizontalVariance(*covariance) > params_.cov_threshold) return reject(GpsRejection::Covariance);

  LocalFix local;
  local.t = fix.t;
  local.covariance = *covariance;
  if (fix.kind == GpsFix::Kind::Geodetic) {
    if (!kind_) enu_.Reset(fix.value.x(), fix.value.y(), fix.value.z());
    enu_.Forward(fix.value.x(), fix.value.y(), fix.value.z(), local.p_enu.x(), local.p_enu.y(),
                 local.p_enu.z());
  } else {
    local.p_enu = fix.value;
  }
  kind_ = fix.kind;
  ++counters_.accepted;
  const auto at = std::upper_bound(fixes_.begin(), fixes_.end(), local.t,
                                   [](double t, const LocalFix& f) { return t < f.t; });
  fixes_.insert(at, local);
  return true;
}

void GpsConverter::pruneBefore(double t) {
  while (!fixes_.empty() && fixes_.front().t < t) fixes_.pop_front();
}

double GpsConverter::newestTime() const {
  return fixes_.empty() ? -std::numeric_limits<double>::infinity() : fixes_.back().t;
}

std::optional<LocalFix> GpsConverter::interpolate(double t, GpsRejection* reason) const {
  auto fail = [&](GpsRejection r) -> std::optional<LocalFix> {
    if (reason) *reason = r;
    return std::nullopt;
  };
  const auto fixes = around(t);
  if (!fixes) return fail(GpsRejection::NoNearbyFix);
  const auto& [a, b] = *fixes;
  if (a.t == b.t) return a;
  if (b.t - a.t > params_.max_time_gap) {
    return fail(GpsRejection::NoNearbyFix);
  }
  const double noise = std::sqrt(largestVariance(a.covariance) + largestVariance(b.covariance));
  if ((b.p_enu - a.p_enu).norm() > params_.max_speed * (b.t - a.t) + params_.jump_sigmas * noise) {
    return fail(GpsRejection::Jump);
  }
  const double alpha = (t - a.t) / (b.t - a.t);
  LocalFix out;
  out.t = t;
  out.p_enu = (1.0 - alpha) * a.p_enu + alpha * b.p_enu;
  out.covariance = (1.0 - alpha) * a.covariance + alpha * b.covariance;
  return out;
}

std::optional<std::pair<LocalFix, LocalFix>> GpsConverter::around(double t) const {
  const auto after = std::lower_bound(fixes_.begin(), fixes_.end(), t,
                                      [](const LocalFix& f, double time) { return f.t < time; });
  if (after != fixes_.end() && after->t == t) return std::make_pair(*after, *after);
  if (after == fixes_.end() || after == fixes_.begin()) return std::nullopt;
  return std::make_pair(*(after - 1), *after);
}

double correlationInflation(double dt, double correlation_time) {
  if (!(correlation_time > 0.0)) return 1.0;
  // Floored: two factors at one instant would otherwise make the second infinitely uncertain.
  const double rho = std::exp(-std::max(std::abs(dt), 1e-3 * correlation_time) / correlation_time);
  return (1.0 + rho) / (1.0 - rho);
}

std::optional<GpsRejection> gpsFactorGate(const LocalFix& fix, const Mat3& estimate_covariance,
                                          const std::optional<Vec3>& last_added_enu,
                                          const GpsConverterParams& params) {
  const double needed = std::min(horizontalVariance(fix.covariance), params.pose_cov_threshold);
  if (!(horizontalVariance(estimate_covariance) > needed)) return GpsRejection::EstimateConfident;
  if (last_added_enu && (fix.p_enu - *last_added_enu).head<2>().norm() < params.min_spacing) {
    return GpsRejection::Spacing;
  }
  return std::nullopt;
}

}  // namespace liosam::graph
