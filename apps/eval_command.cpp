#include <iostream>
#include <memory>

#include "commands.hpp"
#include <fmt/format.h>

#include "liosam/eval/evaluate.hpp"
#include "liosam/eval/loop_check.hpp"
#include "liosam/eval/report.hpp"
#include "liosam/eval/svg_plot.hpp"
#include "liosam/output/g2o_file.hpp"
#include "liosam/output/json_file.hpp"
#include "liosam/output/trajectory_file.hpp"

namespace liosam::apps {
namespace {

struct EvalArgs {
  std::string gt, est, json, svg, graph, keyframes, alignment = "se3";
};

/// Loop edges of graph.g2o against ground truth, with keyframes.tum giving vertex times.
eval::LoopCheck checkLoopsOf(const EvalArgs& args, const Trajectory& gt) {
  std::vector<double> times;
  for (const StampedPose& kf : readTrajectory(args.keyframes)) times.push_back(kf.t);
  return eval::checkLoops(gt, times, readG2o(args.graph));
}

}  // namespace

void addEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Score a trajectory (TUM or KITTI) against ground truth: ATE, RPE, drift");
  cmd->add_option("--gt", args->gt, "ground-truth trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--est", args->est, "estimated trajectory")->required()->check(CLI::ExistingFile);
  cmd->add_option("--align", args->alignment,
                  "se3 (default), sim3, yaw (4 DoF, for gravity-aligned frames) or none")
      ->check(CLI::IsMember({"se3", "sim3", "yaw", "none"}));
  cmd->add_option("--json", args->json, "write the numbers as JSON here");
  cmd->add_option("--svg", args->svg, "write a picture (top view, error over time) here");
  cmd->add_option("--graph", args->graph,
                  "graph.g2o of the run: check its loop factors against the ground truth")
      ->check(CLI::ExistingFile);
  cmd->add_option("--keyframes", args->keyframes, "keyframes.tum of the run (times of the graph's vertices)")
      ->check(CLI::ExistingFile);
  cmd->callback([args] {
    guarded([&] {
      eval::Options options;
      options.alignment = eval::parseAlignment(args->alignment);
      const Trajectory gt = readTrajectory(args->gt);
      const eval::Result result = eval::evaluate(gt, readTrajectory(args->est), options);
      eval::printTable(result, std::cout, args->est);
      nlohmann::json doc = eval::toJson(result);
      if (!args->graph.empty()) {
        if (args->keyframes.empty()) throw std::runtime_error("--graph needs --keyframes (keyframes.tum)");
        const eval::LoopCheck loops = checkLoopsOf(*args, gt);
        std::cout << fmt::format("  loop factors / wrong (>0.5 m or 2 deg)  {} / {} (worst {:.3f} m, {:.2f} deg{})\n",
                                 loops.loops, loops.wrong, loops.worst_translation, loops.worst_rotation,
                                 loops.unchecked ? fmt::format(", {} outside the ground truth", loops.unchecked) : "");
        doc["loops"] = {{"checked", loops.loops}, {"wrong", loops.wrong}, {"unchecked", loops.unchecked},
                        {"worst_translation_m", loops.worst_translation},
                        {"worst_rotation_deg", loops.worst_rotation}};
      }
      if (!args->json.empty()) writeJson(args->json, doc);
      if (!args->svg.empty()) eval::writeSvg(result, args->svg, args->est);
    });
  });
}

}  // namespace liosam::apps
