#include <atomic>
#include <csignal>
#include <memory>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "commands.hpp"
#include "liosam/core/config.hpp"
#include "liosam/io/bag_reader.hpp"
#include "liosam/pipeline/offline_run.hpp"
#include "liosam/pipeline/run_summary.hpp"

namespace liosam::apps {
namespace {

int g_exit_code = 0;
std::atomic<bool> g_interrupted{false};

extern "C" void onSignal(int) { g_interrupted.store(true); }

void listTopics(const std::string& bag) {
  io::BagReader reader(bag);
  fmt::print("{:<40} {:<28} {:>8} {:>10}\n", "topic", "type", "messages", "seconds");
  for (const auto& t : reader.topics())
    fmt::print("{:<40} {:<28} {:>8} {:>10.1f}\n", t.name, t.type, t.count, t.last_time - t.first_time);
}

struct RunArgs {
  pipeline::RunOptions options;
  std::string config;  // empty: the built-in defaults (those of config/params.yaml)
  bool list_topics = false;
};

}  // namespace

int exitCode() { return g_exit_code; }
void setExitCode(int code) { g_exit_code = code; }

void addRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* run = app.add_subcommand("run", "Process a ROS1 bag: trajectory, maps and a run summary");
  run->add_option("--bag,-b", args->options.bag, "ROS1 bag to read")->required();
  run->add_option("--config,-c", args->config, "params.yaml (LIO-SAM format); default: built-in defaults, as in config/params.yaml");
  run->add_option("--out,-o", args->options.out_dir, "output folder (created; only it is written)");
  run->add_option("--duration", args->options.max_duration, "process only the first S seconds");
  run->add_flag("--quiet,-q", args->options.quiet, "no progress bar, warnings and errors only");
  run->add_flag("--list-topics", args->list_topics, "list the bag's topics and exit");
  run->callback([args] {
    guarded([&] {
      if (args->list_topics) {
        listTopics(args->options.bag);
        return;
      }
      if (args->options.out_dir.empty()) throw std::runtime_error("--out is required to run");
      if (args->options.quiet) spdlog::set_level(spdlog::level::warn);
      const Config config = args->config.empty() ? Config{} : loadConfig(args->config);
      std::signal(SIGINT, onSignal);
      std::signal(SIGTERM, onSignal);
      const auto summary = pipeline::runBag(config, args->options, &g_interrupted);
      if (!args->options.quiet) fmt::print("{}\n", pipeline::formatSummary(summary));
      fmt::print("outputs in {}\n", args->options.out_dir);
      if (g_interrupted.load()) setExitCode(130);
    });
  });
}

}  // namespace liosam::apps
