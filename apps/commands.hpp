#pragma once
// The sub-commands of the liosam program; each registers itself on the CLI11 app and runs
// from its callback, recording its exit code.
#include <CLI/CLI.hpp>

namespace liosam::apps {

void addRunCommand(CLI::App& app);
void addSimulateCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addDemoCommand(CLI::App& app);
void addFaultCommand(CLI::App& app);

/// Exit code of the sub-command that ran (0 on success).
int exitCode();
void setExitCode(int code);

/// Runs `body`, turning any exception into a one-line error on stderr and exit code 1.
template <typename F>
void guarded(F&& body) {
  try {
    body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "liosam: error: %s\n", e.what());
    setExitCode(1);
  }
}

}  // namespace liosam::apps
