// The same bag twice through the offline pipeline, the second time while busy processes keep
// every core loaded: every output file must be byte-identical. Scheduling cannot reach the
// result by design: the only threads are TBB loops (front end: projection and smoothness;
// registration: association) in which each task writes its own slots and only integer
// counters are summed; Ceres runs single-threaded (sliding window, pose graph); wall-clock
// time is only measured, never used to decide (offline_run.hpp). This test checks it.
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <filesystem>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "liosam/pipeline/offline_run.hpp"
#include "liosam/pipeline/recording_run.hpp"
#include "liosam/sim/recording.hpp"
#include "liosam/sim/scenario.hpp"

namespace liosam::pipeline {
namespace {

/// One busy-looping child process per requested core while it lives.
class CpuLoad {
 public:
  explicit CpuLoad(unsigned processes) {
    const pid_t parent = ::getpid();
    for (unsigned i = 0; i < processes; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) spin(parent);
      if (pid > 0) children_.push_back(pid);
    }
  }
  CpuLoad(const CpuLoad&) = delete;
  CpuLoad& operator=(const CpuLoad&) = delete;
  ~CpuLoad() { stop(); }

  std::size_t processes() const { return children_.size(); }

  /// Kills the children; returns how many were still spinning until then.
  std::size_t stop() {
    std::size_t spinning = 0;
    for (const pid_t pid : children_) {
      ::kill(pid, SIGKILL);
      int status = 0;
      if (::waitpid(pid, &status, 0) == pid && WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
        ++spinning;
    }
    children_.clear();
    return spinning;
  }

 private:
  /// The child: spins until killed, or until the test process dies (no orphan keeps a core).
  [[noreturn]] static void spin(pid_t parent) {
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(0);
    volatile unsigned long counter = 0;
    for (;;) counter = counter + 1;
  }

  std::vector<pid_t> children_;
};

TEST(DeterminismUnderLoad, SameBagTwiceGivesByteIdenticalOutputs) {
  const std::string dir = (std::filesystem::temp_directory_path() /
                           ("liosam_determinism_test_" + std::to_string(::getpid()))).string();
  std::filesystem::remove_all(dir);
  // Campus scaled to a 54 m loop (44 s, 437 scans): keyframes, loop closures and graph
  // solves. Release: ~17 s of CPU to simulate, ~6 s per run. Since the lidar factor weighs
  // residuals at 2 cm the odometry drifts 1.2 cm over the loop (still 1.2 cm with a 5 s lidar
  // outage), below the graph's 2 cm correction threshold: no correction is reported here,
  // and none on the 95 s campus loop (--scale 0.1, 15 loops, 2 GPS factors) either.
  sim::ScenarioOptions scenario;
  scenario.name = "campus";
  scenario.scale = 0.045;
  const std::string bag = sim::simulateToDirectory(sim::makeScenario(scenario), dir + "/sim").bag_path;
  const auto run = [&](const std::string& out) { return test::runRecording(dir, bag, out); };

  const nlohmann::json idle = run("idle");
  const unsigned cores = std::max(2u, std::thread::hardware_concurrency());
  CpuLoad load(cores);
  ASSERT_EQ(load.processes(), cores);
  const nlohmann::json loaded = run("loaded");
  // The load lasted the whole run: every busy process was still spinning at its end.
  EXPECT_EQ(load.stop(), cores);
  // The run went through every stage whose order could depend on scheduling.
  EXPECT_GT(idle["graph"]["keyframes"].get<int>(), 50);
  EXPECT_GE(idle["graph"]["loops"]["added"].get<int>(), 1);
  EXPECT_GE(idle["graph"]["solves"].get<int>(), 1);
  EXPECT_EQ(idle["odometry"], loaded["odometry"]);
  EXPECT_EQ(idle["graph"], loaded["graph"]);

  for (const char* file : {"trajectory.tum", "trajectory_online.tum", "trajectory_lidar.tum",
                           "trajectory_kitti.txt", "keyframes.tum", "graph.g2o",
                           "map_edges.pcd", "map_planes.pcd", "map_cloud.pcd"}) {
    const std::string a = test::readFile(dir + "/idle/" + file);
    EXPECT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == test::readFile(dir + "/loaded/" + file)) << file << " differs under load";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace liosam::pipeline
