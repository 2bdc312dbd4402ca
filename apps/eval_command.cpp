#include <iostream>
#include <memory>

#include "commands.hpp"
#include "liosam/eval/evaluate.hpp"
#include "liosam/eval/report.hpp"
#include "liosam/eval/svg_plot.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::apps {
namespace {

struct EvalArgs {
  std::string gt, est, json, svg, alignment = "se3";
};

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score a trajectory (TUM or KITTI) against ground truth: ATE, RPE, drift");
  cmd->add_option("--gt", args->gt, "ground-truth trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--est", args->est, "estimated trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--align", args->alignment, "se3 (default), sim3 or none")
      ->check(CLI::IsMember({"se3", "sim3", "none"}));
  cmd->add_option("--json", args->json, "write the numbers as JSON here");
  cmd->add_option("--svg", args->svg, "write a picture (top view, error over time) here");
  cmd->callback([args] {
    guarded([&] {
      eval::Options options;
      options.alignment = args->alignment == "sim3" ? eval::Alignment::Sim3
                          : args->alignment == "none" ? eval::Alignment::None
                                                      : eval::Alignment::SE3;
      const eval::Result result =
          eval::evaluate(readTrajectory(args->gt), readTrajectory(args->est), options);
      eval::printTable(result, std::cout, args->est);
      if (!args->json.empty()) eval::writeJson(result, args->json);
      if (!args->svg.empty()) eval::writeSvg(result, args->svg, args->est);
    });
  });
}

}  // namespace liosam::apps
