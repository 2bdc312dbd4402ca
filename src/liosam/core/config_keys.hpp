#pragma once
// Typed, checked access to the keys of one YAML map, for the config loader. Every read marks
// the key as used (so unused keys can be reported) and every failure throws ConfigError
// naming the file and the key.
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

namespace liosam::config_keys {

class KeyReader {
 public:
  KeyReader(YAML::Node map, std::string source, std::string prefix, std::set<std::string>* used)
      : map_(std::move(map)), source_(std::move(source)), prefix_(std::move(prefix)), used_(used) {}

  bool has(const std::string& key) const;
  YAML::Node node(const std::string& key) const;
  /// "file: key 'lio_sam/N_SCAN'" for messages.
  std::string where(const std::string& key) const;
  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }

  // Each reader leaves `out` untouched when the key is absent.
  void number(const std::string& key, double& out) const;
  void positive(const std::string& key, double& out) const;
  void nonNegative(const std::string& key, double& out) const;
  void positiveInt(const std::string& key, int& out) const;
  void nonNegativeInt(const std::string& key, int& out) const;
  void flag(const std::string& key, bool& out) const;
  void text(const std::string& key, std::string& out) const;
  std::string text(const std::string& key) const;
  /// A sequence of exactly `size` numbers.
  std::vector<double> vector(const std::string& key, std::size_t size) const;

 private:
  YAML::Node map_;
  std::string source_;
  std::string prefix_;
  std::set<std::string>* used_;
};

/// Keys of LIO-SAM's params.yaml that only matter to its ROS nodes' visualisation, threads
/// or frames; accepted without a warning.
bool isIgnoredLioSamKey(const std::string& key);

}  // namespace liosam::config_keys
