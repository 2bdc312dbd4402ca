#pragma once
// Human- and machine-readable forms of an evaluation Result.
#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "liosam/eval/evaluate.hpp"

namespace liosam::eval {

/// A fixed-width table of the headline numbers, titled `name` when given.
void printTable(const Result& result, std::ostream& out, const std::string& name = "");

/// Every number of the Result (not the per-pose arrays) as JSON.
nlohmann::json toJson(const Result& result);

/// toJson written atomically to `path`; throws std::runtime_error naming the path on failure.
void writeJson(const Result& result, const std::string& path);

}  // namespace liosam::eval
