#include "liosam/pipeline/run_summary.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace liosam::pipeline {

nlohmann::json percentiles(std::vector<double> values) {
  if (values.empty()) return {{"median", 0.0}, {"p99", 0.0}, {"max", 0.0}, {"mean", 0.0}};
  std::sort(values.begin(), values.end());
  auto at = [&](double q) {
    return values[std::min(values.size() - 1, static_cast<std::size_t>(q * (values.size() - 1) + 0.5))];
  };
  double sum = 0.0;
  for (double v : values) sum += v;
  return {{"median", at(0.5)}, {"p99", at(0.99)}, {"max", values.back()},
          {"mean", sum / static_cast<double>(values.size())}};
}

void RunStatistics::add(const odometry::ScanResult& r) {
  frontend_ms_.push_back(r.timings.frontend_ms);
  registration_ms_.push_back(r.timings.registration_ms);
  window_ms_.push_back(r.timings.window_ms);
  map_ms_.push_back(r.timings.map_ms);
  graph_ms_.push_back(r.timings.graph_ms);
  total_ms_.push_back(r.timings.total_ms);
  if (r.degenerate) ++degenerate_;
  if (r.registration.iterations > 0) {
    iterations_.push_back(r.registration.iterations);
    map_searches_.push_back(static_cast<double>(r.registration.map_searches));
    if (!r.registration.converged) ++not_converged_;
  }
}

nlohmann::json RunStatistics::toJson() const {
  return {{"scans", scans()},
          {"degenerate_scans", degenerate_},
          {"registration",
           {{"iterations", percentiles(iterations_)},
            {"map_searches", percentiles(map_searches_)},
            {"not_converged", not_converged_}}},
          {"ms_per_scan",
           {{"frontend", percentiles(frontend_ms_)},
            {"registration", percentiles(registration_ms_)},
            {"estimator", percentiles(window_ms_)},
            {"map_update", percentiles(map_ms_)},
            {"graph", percentiles(graph_ms_)},
            {"total", percentiles(total_ms_)}}}};
}

nlohmann::json countersToJson(const odometry::OdometryCounters& c) {
  return {{"scans", c.scans},
          {"keyframes", c.keyframes},
          {"degenerate", c.degenerate},
          {"imu_only", c.imu_only},
          {"reinitializations", c.reinitializations},
          {"waiting_for_imu", c.waiting_for_imu},
          {"constant_velocity_deskew", c.constant_velocity_deskew},
          {"imu_gap_scans", c.imu_gap_scans},
          {"map_reseeds", c.map_reseeds},
          {"unconstrained_translation", c.unconstrained_translation}};
}

nlohmann::json readStatsToJson(const io::ReadStats& s) {
  return {{"imu_messages", s.imu},
          {"cloud_messages", s.clouds},
          {"gps_messages", s.gps},
          {"skipped_bad_messages", s.skipped_bad},
          {"rewound", s.rewound},
          {"stamped_ahead", s.stamped_ahead},
          {"backwards_stamps", s.backwards_stamps},
          {"zero_stamps", s.zero_stamps},
          {"late_messages", s.late},
          {"cloud_points_in", s.cloud_points_in},
          {"cloud_points_dropped", s.cloud_points_dropped},
          {"cloud_invalid_ring", s.cloud_invalid_ring}};
}

nlohmann::json imuStatsToJson(const imu::ImuBuffer& buffer) {
  const auto& s = buffer.stats();
  return {{"accepted", s.accepted},         {"duplicates", s.duplicates},
          {"out_of_order", s.out_of_order}, {"non_finite", s.non_finite},
          {"gaps", s.gaps},                 {"longest_gap_s", s.longest_gap},
          {"saturated", s.saturated},       {"measured_rate_hz", s.measured_rate},
          {"rate_mismatch", s.rate_mismatch}};
}

nlohmann::json graphCountersToJson(const graph::GraphCounters& c) {
  nlohmann::json gps_rejected = nlohmann::json::object(), loop_rejected = nlohmann::json::object();
  for (std::size_t i = 0; i < c.gps.rejected.size(); ++i)
    gps_rejected[graph::toString(static_cast<graph::GpsRejection>(i))] = c.gps.rejected[i];
  for (std::size_t i = 0; i < c.loops.rejected.size(); ++i)
    loop_rejected[graph::toString(static_cast<graph::LoopRejection>(i))] = c.loops.rejected[i];
  return {{"keyframes", c.keyframes},
          {"solves", c.solves},
          {"loops_agreeing", c.loops_agreeing},
          {"corrections", c.corrections},
          {"gps",
           {{"received", c.gps.received},
            {"accepted", c.gps.accepted},
            {"added", c.gps.added},
            {"pending_alignment", c.gps_pending},
            {"rejected", c.gps.rejectedTotal()},
            {"rejected_by_reason", gps_rejected}}},
          {"loops",
           {{"searches", c.loops.checks},
            {"distance_candidates", c.loops.distance_candidates},
            {"scan_context_candidates", c.loops.scan_context_candidates},
            {"added", c.loops.accepted},
            {"rejected", c.loops.rejectedTotal()},
            {"rejected_by_reason", loop_rejected}}}};
}

nlohmann::json extrinsicCheckToJson(const ExtrinsicCheckStats& s) {
  const auto test = [](const AgreementTest& t, double signal_scale) {
    return nlohmann::json{{"verdict", toString(t.verdict)},
                          {"samples", t.samples},
                          {"signal", t.signal * signal_scale},
                          {"disagreement", t.disagreement()}};
  };
  // ground_angle_deg -1: the first scan had no plane to take for the ground (JSON has no
  // "none" that every reader treats alike).
  return {{"verdict", toString(s.verdict)},
          {"mismatches", s.verdict == ExtrinsicVerdict::Disagrees ? 1 : 0},
          {"ground_angle_deg", s.ground_angle_deg.value_or(-1.0)},
          {"rotation", test(s.rotation, 180.0 / 3.141592653589793)}};  // signal in deg
}

std::string formatSummary(const nlohmann::json& s) {
  const auto reasons = [](const nlohmann::json& by_reason) {
    std::string text;
    for (const auto& [reason, count] : by_reason.items())
      if (count.get<std::size_t>() > 0) text += fmt::format("{}{} {}", text.empty() ? "" : ", ", reason, count.get<std::size_t>());
    return text.empty() ? text : " (" + text + ")";
  };
  const auto graphLine = [&](const nlohmann::json& g) {
    const auto& gps = g["gps"];
    const auto& loops = g["loops"];
    return fmt::format(
        "\nGPS: {} fixes, {} factors added, {} not added{}\nloops: {} candidates, {} factors added, {} rejected{}; "
        "{} graph corrections",
        gps["received"].get<std::size_t>(), gps["added"].get<std::size_t>(), gps["rejected"].get<std::size_t>(),
        reasons(gps["rejected_by_reason"]),
        loops["distance_candidates"].get<std::size_t>() + loops["scan_context_candidates"].get<std::size_t>(),
        loops["added"].get<std::size_t>(), loops["rejected"].get<std::size_t>(),
        reasons(loops["rejected_by_reason"]), g["corrections"].get<std::size_t>());
  };
  const auto& total = s["ms_per_scan"]["total"];
  return fmt::format(
      "{} scans, {} keyframes in {:.1f} s: {:.1f}x real time, {:.2f} ms/scan median "
      "(p99 {:.2f}), peak memory {:.0f} MiB{}",
      s["scans"].get<std::size_t>(), s["odometry"]["keyframes"].get<std::size_t>(),
      s["wall_seconds"].get<double>(), s["real_time_factor"].get<double>(),
      total["median"].get<double>(), total["p99"].get<double>(), s["peak_rss_mib"].get<double>(),
      s["interrupted"].get<bool>() ? " (interrupted: outputs cover the part processed)" : "") +
         (s.contains("graph") ? graphLine(s["graph"]) : std::string());
}

}  // namespace liosam::pipeline
