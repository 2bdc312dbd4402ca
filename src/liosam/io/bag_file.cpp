#include "liosam/io/bag_file.hpp"

#include <cerrno>
#include <cstring>
#include <exception>
#include <filesystem>
#include <fstream>

#include <rosbag/bag.h>
#include <rosbag/exceptions.h>

#include "liosam/io/bag_error.hpp"

namespace liosam::io {
namespace {

namespace fs = std::filesystem;

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;

// What a file that is not a ROS1 bag probably is, from its first bytes.
std::string guessFormat(const std::string& head) {
  if (head.rfind("SQLite format 3", 0) == 0) return " (it is an SQLite file: a ROS2 .db3 bag?)";
  if (head.rfind("\x89MCAP", 0) == 0) return " (it is an MCAP file: a ROS2 bag?)";
  if (head.rfind("#ROSBAG V", 0) == 0) return " (unsupported version " + head.substr(8, 4) + ")";
  return "";
}

}  // namespace

void checkBagFile(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw BagError("cannot open bag '" + path + "': no such file");
  if (fs::is_directory(status)) {
    const bool ros2 = fs::exists(fs::path(path) / "metadata.yaml", ec);
    throw BagError("cannot open bag '" + path + "': it is a directory" +
                   (ros2 ? " (a ROS2 bag? only ROS1 .bag files are supported)" : ""));
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw BagError("cannot open bag '" + path + "': " + std::strerror(errno));
  std::string head(16, '\0');  // enough to recognize other formats too
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.compare(0, kMagicSize, kMagic) != 0) {
    throw BagError("'" + path + "' is not a ROS1 bag: it does not start with '#ROSBAG V2.0'" +
                   guessFormat(head));
  }
}

void openBagForReading(rosbag::Bag& bag, const std::string& path) {
  checkBagFile(path);
  try {
    bag.open(path, rosbag::bagmode::Read);
  } catch (const rosbag::BagUnindexedException&) {
    throw BagError("bag '" + path +
                   "' is unindexed (was the recording interrupted?): run `rosbag reindex` on it");
  } catch (const std::exception& e) {
    throw BagError("bag '" + path + "' is truncated or corrupt (rosbag: " + e.what() +
                   "); `rosbag reindex` may recover a cut recording");
  }
}

}  // namespace liosam::io
