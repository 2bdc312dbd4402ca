// liosam: lidar-inertial odometry and mapping over ROS1 bags. One program, sub-commands:
//   run       a bag -> trajectory, maps, summary
//   simulate  write a realistic simulated bag with ground truth
//   eval      score a trajectory against ground truth
//   demo      simulate a short scenario, run it, evaluate it
//   inject-fault  copy a bag with one sensor fault injected
#include <malloc.h>

#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "commands.hpp"

int main(int argc, char** argv) {
  // Every scan allocates and frees a few MB of clouds; by default glibc hands such blocks
  // back to the kernel and faults them in again on the next scan (a quarter of the front
  // end's time in perf). Keeping them costs no more than the peak, which the run reports.
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  CLI::App app{"liosam: tightly-coupled lidar-inertial odometry via smoothing and mapping"};
  app.require_subcommand(1);
  liosam::apps::addRunCommand(app);
  liosam::apps::addSimulateCommand(app);
  liosam::apps::addEvalCommand(app);
  liosam::apps::addDemoCommand(app);
  liosam::apps::addFaultCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return liosam::apps::exitCode();
}
