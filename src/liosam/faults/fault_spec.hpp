#pragma once
// A fault named on the command line: NAME[:key=value,key=value...], e.g. "imu-gap:at=8,length=0.5".
// Values are numbers (times in seconds after the bag's first message) except where a fault
// documents a word (stamp-jump's topic=imu|lidar|all).
#include <map>
#include <set>
#include <string>

namespace liosam::faults {

struct FaultSpec {
  std::string name;
  std::map<std::string, std::string> params;

  /// The number under `key`, or `fallback` when absent; throws std::invalid_argument naming
  /// the fault and key when the value is not a finite number.
  double number(const std::string& key, double fallback) const;
  /// The word under `key`, or `fallback` when absent.
  std::string word(const std::string& key, const std::string& fallback) const;
  /// Throws std::invalid_argument naming the first key not in `known`.
  void requireOnly(const std::set<std::string>& known) const;
};

/// Parses NAME[:key=value,...]; throws std::invalid_argument on an empty name, a parameter
/// without '=' or a key given twice.
FaultSpec parseFaultSpec(const std::string& text);

}  // namespace liosam::faults
