#include "liosam/output/keyframe_cloud_file.hpp"

#include <array>
#include <stdexcept>

#include <fmt/format.h>

namespace liosam {
namespace {

constexpr std::array<char, 8> kMagic = {'L', 'I', 'O', 'S', 'A', 'M', 'K', 'C'};
constexpr std::uint32_t kVersion = 1;
// The largest cloud a record may claim: far above any lidar's points per sweep, so that a
// corrupt count is refused before it allocates.
constexpr std::uint32_t kMaxPoints = 50'000'000;

template <typename T>
void put(std::ofstream& out, const T& value) {
  out.write(reinterpret_cast<const char*>(&value), sizeof(T));
}

template <typename T>
bool get(std::ifstream& in, T* value) {
  return static_cast<bool>(in.read(reinterpret_cast<char*>(value), sizeof(T)));
}

}  // namespace

KeyframeCloudWriter::KeyframeCloudWriter(const std::string& path)
    : path_(path), out_(path, std::ios::binary | std::ios::trunc) {
  if (!out_) throw std::runtime_error(fmt::format("cannot write keyframe clouds to '{}'", path));
  out_.write(kMagic.data(), kMagic.size());
  put(out_, kVersion);
  out_.flush();
}

void KeyframeCloudWriter::append(int id, double t, const std::vector<Eigen::Vector3f>& points) {
  put(out_, static_cast<std::int32_t>(id));
  put(out_, static_cast<std::uint32_t>(points.size()));
  put(out_, t);
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "Vector3f is three packed floats");
  out_.write(reinterpret_cast<const char*>(points.data()),
             static_cast<std::streamsize>(points.size() * sizeof(Eigen::Vector3f)));
  out_.flush();
  if (!out_) {
    throw std::runtime_error(
        fmt::format("writing keyframe {}'s cloud to '{}' failed (disk full?)", id, path_));
  }
}

KeyframeCloudReader::KeyframeCloudReader(const std::string& path)
    : path_(path), in_(path, std::ios::binary) {
  std::array<char, 8> magic{};
  std::uint32_t version = 0;
  if (!in_) throw std::runtime_error(fmt::format("cannot open keyframe clouds '{}'", path));
  if (!in_.read(magic.data(), magic.size()) || magic != kMagic || !get(in_, &version) ||
      version != kVersion) {
    throw std::runtime_error(fmt::format("'{}' is not a keyframe cloud file (version {})", path, kVersion));
  }
}

bool KeyframeCloudReader::next(KeyframeCloud* cloud) {
  std::int32_t id = 0;
  std::uint32_t n = 0;
  double t = 0.0;
  if (!get(in_, &id)) {
    damaged_ = in_.gcount() != 0;  // a clean end of file reads no byte of the next id
    return false;
  }
  if (!get(in_, &n) || !get(in_, &t) || n > kMaxPoints) {
    damaged_ = true;
    return false;
  }
  cloud->id = id;
  cloud->t = t;
  cloud->points.resize(n);
  if (!in_.read(reinterpret_cast<char*>(cloud->points.data()),
                static_cast<std::streamsize>(n * sizeof(Eigen::Vector3f)))) {
    damaged_ = true;
    return false;
  }
  return true;
}

}  // namespace liosam
