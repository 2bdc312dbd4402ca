#include "liosam/faults/fault_spec.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace liosam::faults {

double FaultSpec::number(const std::string& key, double fallback) const {
  const auto it = params.find(key);
  if (it == params.end()) return fallback;
  std::size_t used = 0;
  double value = 0.0;
  try {
    value = std::stod(it->second, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != it->second.size() || !std::isfinite(value)) {
    throw std::invalid_argument("fault '" + name + "': " + key + "=" + it->second +
                                " is not a number");
  }
  return value;
}

std::string FaultSpec::word(const std::string& key, const std::string& fallback) const {
  const auto it = params.find(key);
  return it == params.end() ? fallback : it->second;
}

void FaultSpec::requireOnly(const std::set<std::string>& known) const {
  for (const auto& [key, value] : params) {
    if (known.count(key) == 0) {
      std::string list;
      for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
      throw std::invalid_argument("fault '" + name + "' has no parameter '" + key +
                                  "' (it takes: " + (list.empty() ? "none" : list) + ")");
    }
  }
}

FaultSpec parseFaultSpec(const std::string& text) {
  FaultSpec spec;
  const std::size_t colon = text.find(':');
  spec.name = text.substr(0, colon);
  if (spec.name.empty()) throw std::invalid_argument("fault '" + text + "' has no name");
  if (colon == std::string::npos) return spec;
  std::stringstream rest(text.substr(colon + 1));
  std::string item;
  while (std::getline(rest, item, ',')) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw std::invalid_argument("fault '" + spec.name + "': parameter '" + item +
                                  "' is not key=value");
    }
    const std::string key = item.substr(0, eq);
    if (!spec.params.emplace(key, item.substr(eq + 1)).second) {
      throw std::invalid_argument("fault '" + spec.name + "': parameter '" + key + "' given twice");
    }
  }
  return spec;
}

}  // namespace liosam::faults
