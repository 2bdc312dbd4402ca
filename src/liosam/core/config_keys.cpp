#include "liosam/core/config_keys.hpp"

#include <cmath>

#include <fmt/format.h>

#include "liosam/core/config.hpp"

namespace liosam::config_keys {

bool KeyReader::has(const std::string& key) const { return static_cast<bool>(map_[key]); }

YAML::Node KeyReader::node(const std::string& key) const {
  if (used_) used_->insert(key);
  return map_[key];
}

std::string KeyReader::where(const std::string& key) const {
  return fmt::format("{}: key '{}{}'", source_, prefix_, key);
}

void KeyReader::number(const std::string& key, double& out) const {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  double value = 0.0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    value = n.as<double>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(key) + ": must be a number");
  }
  if (!std::isfinite(value)) throw ConfigError(where(key) + ": must be finite");
  out = value;
}

void KeyReader::positive(const std::string& key, double& out) const {
  double v = out;
  number(key, v);
  if (!(v > 0.0)) throw ConfigError(fmt::format("{}: must be > 0 (got {})", where(key), v));
  out = v;
}

void KeyReader::nonNegative(const std::string& key, double& out) const {
  double v = out;
  number(key, v);
  if (v < 0.0) throw ConfigError(fmt::format("{}: must be >= 0 (got {})", where(key), v));
  out = v;
}

void KeyReader::nonNegativeInt(const std::string& key, int& out) const {
  if (!has(key)) return;
  const YAML::Node n = node(key);
  long long value = 0;
  try {
    if (!n.IsScalar()) throw YAML::Exception(YAML::Mark(), "not a scalar");
    value = n.as<long long>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(key) + ": must be an integer");
  }
  if (value < 0 || value > 1000000000)
    throw ConfigError(fmt::format("{}: must be >= 0 (got {})", where(key), value));
  out = static_cast<int>(value);
}

void KeyReader::positiveInt(const std::string& key, int& out) const {
  int v = out;
  nonNegativeInt(key, v);
  if (v == 0) throw ConfigError(where(key) + ": must be > 0 (got 0)");
  out = v;
}

void KeyReader::flag(const std::string& key, bool& out) const {
  if (!has(key)) return;
  try {
    out = node(key).as<bool>();
  } catch (const YAML::Exception&) {
    throw ConfigError(where(key) + ": must be true or false");
  }
}

void KeyReader::text(const std::string& key, std::string& out) const {
  if (has(key)) out = text(key);
}

std::string KeyReader::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsScalar()) throw ConfigError(where(key) + ": must be a string");
  return n.as<std::string>();
}

std::vector<double> KeyReader::vector(const std::string& key, std::size_t size) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != size)
    throw ConfigError(fmt::format("{}: must be a list of {} numbers", where(key), size));
  std::vector<double> values;
  for (const auto& item : n) {
    try {
      values.push_back(item.as<double>());
    } catch (const YAML::Exception&) {
      throw ConfigError(fmt::format("{}: must be a list of {} numbers", where(key), size));
    }
    if (!std::isfinite(values.back())) throw ConfigError(where(key) + ": must be finite");
  }
  return values;
}

bool isIgnoredLioSamKey(const std::string& key) {
  static const std::set<std::string> kKeys = {
      "odomTopic", "lidarFrame", "baselinkFrame", "odometryFrame", "mapFrame", "savePCD",
      "savePCDDirectory", "numberOfCores", "surroundingKeyframeSize",
      "globalMapVisualizationSearchRadius", "globalMapVisualizationPoseDensity",
      "globalMapVisualizationLeafSize"};
  return kKeys.count(key) > 0;
}

}  // namespace liosam::config_keys
