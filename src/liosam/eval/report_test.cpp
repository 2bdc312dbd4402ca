#include "liosam/eval/report.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "liosam/eval/svg_plot.hpp"

namespace liosam::eval {
namespace {

Result sampleResult() {
  Trajectory gt, est;
  for (int i = 0; i <= 1500; ++i) {
    const double t = 0.1 * i;
    Pose g = Pose::Identity();
    g.translation() = Vec3(t, 0.0, 0.0);
    Pose e = g;
    e.translation().y() = 0.001 * t;
    gt.push_back({t, g});
    est.push_back({t, e});
  }
  Options o;
  o.alignment = Alignment::None;
  return evaluate(gt, est, o);
}

TEST(Report, TableAndJsonCarryTheNumbers) {
  const Result r = sampleResult();
  std::ostringstream table;
  printTable(r, table, "run <1>");
  EXPECT_NE(table.str().find("run <1>"), std::string::npos);
  EXPECT_NE(table.str().find("end-to-end error [m]"), std::string::npos);
  EXPECT_NE(table.str().find("0.1500"), std::string::npos);  // end-to-end 0.15 m
  const nlohmann::json j = toJson(r);
  EXPECT_NEAR(j["end_to_end_m"].get<double>(), 0.15, 1e-9);
  EXPECT_NEAR(j["path_length_m"].get<double>(), 150.0, 1e-9);
  EXPECT_EQ(j["matched"].get<std::size_t>(), 1501u);
  EXPECT_EQ(j["rpe_segments"].size(), 1u);
  EXPECT_EQ(j["alignment"], "none");

  const auto dir = std::filesystem::temp_directory_path() / ("liosam_eval_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  writeJson(r, (dir / "r.json").string());
  std::ifstream in(dir / "r.json");
  const nlohmann::json back = nlohmann::json::parse(in);
  EXPECT_EQ(back, j);
  writeSvg(r, (dir / "r.svg").string(), "a & b");
  std::ifstream svg(dir / "r.svg");
  const std::string text((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_NE(text.find("a &amp; b"), std::string::npos);
  EXPECT_NE(text.find("<polyline"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(Report, SvgThinsLongTrajectories) {
  Result r = sampleResult();
  const std::string s = svgPlot(r, "t");
  // Three polylines of at most ~4000 vertices each.
  std::size_t commas = 0;
  for (char c : s) commas += c == ',';
  EXPECT_LT(commas, 3 * 4100u);
  EXPECT_GT(commas, 3 * 1000u);
}

}  // namespace
}  // namespace liosam::eval
