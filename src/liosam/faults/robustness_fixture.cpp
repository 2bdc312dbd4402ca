#include "robustness_fixture.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "liosam/faults/bag_rewrite.hpp"
#include "liosam/output/keyframe_cloud_file.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/output/trajectory_file.hpp"
#include "liosam/pipeline/offline_run.hpp"
#include "liosam/sim/recording.hpp"

namespace liosam::faults::test {
namespace fs = std::filesystem;

namespace {

const fs::path& dataDir() {
  static const fs::path dir = LIOSAM_ROBUSTNESS_DIR;
  return dir;
}

/// Holds an exclusive lock on `path` for its lifetime.
class FileLock {
 public:
  explicit FileLock(const fs::path& path) : fd_(::open(path.c_str(), O_CREAT | O_RDWR, 0644)) {
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~FileLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

/// A token of the line reads as NaN or infinity (nlohmann::json writes both as null).
bool hasNonFiniteToken(const std::string& line, bool json) {
  std::string token;
  auto bad = [&] {
    std::string t(token);
    token.clear();
    std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
    if (!t.empty() && (t[0] == '-' || t[0] == '+')) t.erase(0, 1);
    return t == "nan" || t == "inf" || t == "infinity" || (json && t == "null");
  };
  for (char c : line) {
    if (std::isspace(static_cast<unsigned char>(c)) || std::strchr(",:[]{}\"", c) != nullptr) {
      if (bad()) return true;
    } else {
      token.push_back(c);
    }
  }
  return bad();
}

}  // namespace

Recording simulated(const std::string& key, const sim::ScenarioOptions& options) {
  fs::create_directories(dataDir());
  const fs::path dir = dataDir() / key;
  Recording r{dir.string(), (dir / (options.name + ".bag")).string(),
              (dir / "groundtruth.tum").string(), (dir / "params.yaml").string()};
  FileLock lock(dataDir() / (key + ".lock"));
  if (!fs::exists(dir / "ready")) {
    fs::remove_all(dir);
    sim::simulateToDirectory(sim::makeScenario(options), dir.string());
    std::ofstream(dir / "ready") << "simulated\n";
  }
  return r;
}

namespace {

/// The first `seconds` of a scenario, cached under "<name><seconds>".
Recording scenarioStart(const std::string& name, int seconds) {
  sim::ScenarioOptions options;
  options.name = name;
  options.duration = seconds;
  return simulated(name + std::to_string(seconds), options);
}

}  // namespace

const Recording& campus() {
  static const Recording r = scenarioStart("campus", 25);
  return r;
}

std::string caseDir(const std::string& name) { return (dataDir() / "runs" / name).string(); }

CaseResult runCase(const std::string& name, const std::string& bag, const Config& config,
                   const Recording& recording) {
  CaseResult result;
  result.out_dir = caseDir(name);
  fs::remove_all(result.out_dir);
  pipeline::RunOptions options;
  options.bag = bag;
  options.out_dir = result.out_dir;
  options.quiet = true;
  result.summary = pipeline::runBag(config, options);
  result.error = eval::evaluate(readTrajectory(recording.groundtruth),
                                readTrajectory(result.out_dir + "/trajectory.tum"));
  return result;
}

const Recording& drive() {
  static const Recording r = scenarioStart("drive", 30);
  return r;
}

const Recording& rotation() {
  static const Recording r = scenarioStart("rotation", 17);
  return r;
}

CaseResult runFault(const std::string& name, const std::string& fault, const Recording& rec) {
  const fs::path bags = dataDir() / "bags";
  fs::create_directories(bags);
  const std::string bag = (bags / (name + ".bag")).string();
  const RewriteCounts rewrite = injectFault(rec.bag, bag, fault);
  CaseResult result = runCase(name, bag, loadConfig(rec.params), rec);
  result.rewrite = rewrite;
  fs::remove(bag);
  return result;
}

std::string nonFiniteOutput(const std::string& dir) {
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path& p = entry.path();
    if (p.extension() == ".pcd") {
      for (const MapPoint& q : readPcd(p.string()))
        if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return p.string();
      continue;
    }
    if (p.extension() == ".bin") {  // keyframe_clouds.bin
      KeyframeCloudReader reader(p.string());
      KeyframeCloud cloud;
      while (reader.next(&cloud))
        for (const Eigen::Vector3f& q : cloud.points)
          if (!q.allFinite()) return p.string() + ": keyframe " + std::to_string(cloud.id);
      if (reader.damaged()) return p.string() + ": damaged record";
      continue;
    }
    std::ifstream in(p);
    std::string line;
    for (int n = 1; std::getline(in, line); ++n)
      if (hasNonFiniteToken(line, p.extension() == ".json")) return p.string() + ":" + std::to_string(n) + ": " + line;
  }
  return {};
}

}  // namespace liosam::faults::test
