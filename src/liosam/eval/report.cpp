#include "liosam/eval/report.hpp"

#include <fmt/format.h>

#include "liosam/output/json_file.hpp"

namespace liosam::eval {
namespace {

nlohmann::json statsJson(const ErrorStats& s) {
  return {{"rmse", s.rmse}, {"mean", s.mean}, {"median", s.median},
          {"max", s.max},   {"std", s.std},   {"count", s.count}};
}

}  // namespace

void printTable(const Result& r, std::ostream& out, const std::string& name) {
  if (!name.empty()) out << name << "\n";
  auto row = [&](const std::string& label, const std::string& value) {
    out << fmt::format("  {:<34} {}\n", label, value);
  };
  row("matched poses", fmt::format("{} (gt {}, est {})", r.matched, r.gt_poses, r.est_poses));
  row("duration / path length", fmt::format("{:.1f} s / {:.1f} m", r.duration, r.path_length));
  row("alignment", toString(r.alignment) +
                       (r.alignment == Alignment::Sim3 ? fmt::format(" (scale {:.5f})", r.align.scale) : ""));
  row("ATE translation rmse / max [m]",
      fmt::format("{:.4f} / {:.4f}", r.ate_translation.rmse, r.ate_translation.max));
  row("ATE rotation rmse / max [deg]",
      fmt::format("{:.3f} / {:.3f}", r.ate_rotation.rmse, r.ate_rotation.max));
  row(fmt::format("RPE {:g} s translation rmse [m]", r.rpe_delta),
      fmt::format("{:.4f}", r.rpe_delta_translation.rmse));
  row(fmt::format("RPE {:g} s rotation rmse [deg]", r.rpe_delta),
      fmt::format("{:.3f}", r.rpe_delta_rotation.rmse));
  if (!r.segments.empty()) {
    row("RPE segments translation [%]", fmt::format("{:.3f}", r.rpe_translation_percent));
    row("RPE segments rotation [deg/m]", fmt::format("{:.5f}", r.rpe_rotation_deg_per_m));
    for (const SegmentError& s : r.segments)
      row(fmt::format("  {:g} m ({} segments)", s.length, s.count),
          fmt::format("{:.3f} %  {:.5f} deg/m", s.translation_percent, s.rotation_deg_per_m));
  }
  row("end-to-end error [m]", fmt::format("{:.4f}", r.end_to_end));
  row("drift [% of path]", fmt::format("{:.4f}", r.drift_percent));
}

nlohmann::json toJson(const Result& r) {
  nlohmann::json segs = nlohmann::json::array();
  for (const SegmentError& s : r.segments)
    segs.push_back({{"length_m", s.length},
                    {"translation_percent", s.translation_percent},
                    {"rotation_deg_per_m", s.rotation_deg_per_m},
                    {"count", s.count}});
  const Mat3& R = r.align.R;
  return {
      {"matched", r.matched},
      {"gt_poses", r.gt_poses},
      {"est_poses", r.est_poses},
      {"duration_s", r.duration},
      {"path_length_m", r.path_length},
      {"alignment", toString(r.alignment)},
      {"alignment_transform",
       {{"rotation", {R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)}},
        {"translation", {r.align.t.x(), r.align.t.y(), r.align.t.z()}},
        {"scale", r.align.scale}}},
      {"ate_translation_m", statsJson(r.ate_translation)},
      {"ate_rotation_deg", statsJson(r.ate_rotation)},
      {"rpe_delta_s", r.rpe_delta},
      {"rpe_delta_translation_m", statsJson(r.rpe_delta_translation)},
      {"rpe_delta_rotation_deg", statsJson(r.rpe_delta_rotation)},
      {"rpe_segments", segs},
      {"rpe_translation_percent", r.rpe_translation_percent},
      {"rpe_rotation_deg_per_m", r.rpe_rotation_deg_per_m},
      {"end_to_end_m", r.end_to_end},
      {"drift_percent", r.drift_percent},
  };
}

void writeJson(const Result& r, const std::string& path) { liosam::writeJson(path, toJson(r)); }

}  // namespace liosam::eval
