#include "liosam/output/json_file.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam {

void writeJson(const std::string& path, const nlohmann::json& document) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::trunc);
    if (!out) throw std::runtime_error(fmt::format("cannot write '{}'", path));
    out << document.dump(2) << '\n';
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace liosam
