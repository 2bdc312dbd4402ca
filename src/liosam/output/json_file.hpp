#pragma once
// JSON documents (run summaries, evaluation results) written atomically: to a temporary file
// that is then renamed, so a reader never sees half a file.
#include <string>

#include <nlohmann/json.hpp>

namespace liosam {

void writeJson(const std::string& path, const nlohmann::json& document);

}  // namespace liosam
