// `liosam demo`: the whole system on a built-in scenario, in one command. Simulates a short
// recording with exact ground truth, runs it as `liosam run` would, scores it as
// `liosam eval` would, and prints accuracy and speed.
#include <filesystem>
#include <iostream>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "liosam/core/config.hpp"
#include "liosam/eval/evaluate.hpp"
#include "liosam/eval/report.hpp"
#include "liosam/eval/svg_plot.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/offline_run.hpp"
#include "liosam/pipeline/run_summary.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::apps {
namespace {

struct DemoArgs {
  sim::ScenarioOptions scenario;
  std::string out = "demo_output";
  bool quiet = false;
};

}  // namespace

void addDemoCommand(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  // The campus walk shrunk to a 75 m loop (58 s) that returns to its start: the loop
  // closure has something to close.
  args->scenario.name = "campus";
  args->scenario.scale = 0.06;
  CLI::App* cmd = app.add_subcommand("demo", "Simulate a short scenario, run it and evaluate it");
  cmd->add_option("--scenario,-s", args->scenario.name, "scenario to simulate");
  cmd->add_option("--duration,-d", args->scenario.duration, "seconds to simulate (0 = the whole path)");
  cmd->add_option("--scale", args->scenario.scale, "shrink the scenario's path (0, 1]");
  cmd->add_option("--seed", args->scenario.seed, "world and noise seed");
  cmd->add_option("--out,-o", args->out, "output folder");
  cmd->add_flag("--quiet,-q", args->quiet, "no progress bar");
  cmd->callback([args] {
    guarded([&] {
      const std::string sim_dir = args->out + "/sim";
      const std::string run_dir = args->out + "/run";
      fmt::print("1/3 simulating '{}' (scale {:g}{}) into {}\n", args->scenario.name, args->scenario.scale,
                 args->scenario.duration > 0.0 ? fmt::format(", {:.0f} s", args->scenario.duration) : "",
                 sim_dir);
      const sim::Scenario scenario = sim::makeScenario(args->scenario);
      const sim::RecordingSummary recording = sim::simulateToDirectory(scenario, sim_dir);

      fmt::print("2/3 running liosam on {}\n", recording.bag_path);
      const Config config = loadConfig(sim_dir + "/params.yaml");
      pipeline::RunOptions options;
      options.bag = recording.bag_path;
      options.out_dir = run_dir;
      options.quiet = args->quiet;
      const auto summary = pipeline::runBag(config, options);
      fmt::print("{}\n", pipeline::formatSummary(summary));

      fmt::print("3/3 evaluating against ground truth\n");
      const eval::Result result = eval::evaluate(readTrajectory(sim_dir + "/groundtruth.tum"),
                                                 readTrajectory(run_dir + "/trajectory.tum"));
      eval::printTable(result, std::cout, "liosam demo: " + args->scenario.name);
      eval::writeJson(result, run_dir + "/eval.json");
      eval::writeSvg(result, run_dir + "/eval.svg", "liosam demo: " + args->scenario.name);
      fmt::print("ATE RMSE {:.3f} m, drift {:.3f} % of {:.0f} m, {:.2f} ms/scan median, {:.1f}x real time\n"
                 "outputs: {} (trajectory, maps, summary.json, eval.json, eval.svg)\n",
                 result.ate_translation.rmse, result.drift_percent, result.path_length,
                 summary["ms_per_scan"]["total"]["median"].get<double>(),
                 summary["real_time_factor"].get<double>(), run_dir);
    });
  });
}

}  // namespace liosam::apps
