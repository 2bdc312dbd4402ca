#include "liosam/output/keyframe_cloud_file.hpp"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace liosam {
namespace {

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("liosam_kc_" + name)).string();
}

std::vector<KeyframeCloud> sample() {
  return {{0, 100.25, {{1.f, 2.f, 3.f}, {-4.5f, 0.125f, 1e-7f}}},
          {1, 100.75, {}},
          {2, 101.5, {{1e4f, -1e4f, 3.3f}}}};
}

std::vector<KeyframeCloud> readAll(const std::string& path, bool* damaged) {
  KeyframeCloudReader reader(path);
  std::vector<KeyframeCloud> clouds;
  KeyframeCloud cloud;
  while (reader.next(&cloud)) clouds.push_back(cloud);
  *damaged = reader.damaged();
  return clouds;
}

TEST(KeyframeCloudFile, RecordsReadBackExactlyInOrder) {
  const std::string path = tempPath("roundtrip.bin");
  {
    KeyframeCloudWriter writer(path);
    for (const KeyframeCloud& c : sample()) writer.append(c.id, c.t, c.points);
  }
  bool damaged = true;
  const std::vector<KeyframeCloud> read = readAll(path, &damaged);
  EXPECT_FALSE(damaged);
  ASSERT_EQ(read.size(), 3u);
  for (std::size_t i = 0; i < read.size(); ++i) {
    EXPECT_EQ(read[i].id, sample()[i].id);
    EXPECT_EQ(read[i].t, sample()[i].t);
    EXPECT_EQ(read[i].points, sample()[i].points);
  }
}

TEST(KeyframeCloudFile, EachRecordIsOnDiskOnceAppended) {
  const std::string path = tempPath("flushed.bin");
  KeyframeCloudWriter writer(path);  // still open, as in a run that is killed
  writer.append(7, 3.0, {{1.f, 1.f, 1.f}});
  bool damaged = true;
  const std::vector<KeyframeCloud> read = readAll(path, &damaged);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].id, 7);
  EXPECT_FALSE(damaged);
}

TEST(KeyframeCloudFile, RecordCutShortEndsTheReadingAndIsReported) {
  const std::string path = tempPath("cut.bin");
  {
    KeyframeCloudWriter writer(path);
    for (const KeyframeCloud& c : sample()) writer.append(c.id, c.t, c.points);
  }
  std::filesystem::resize_file(path, std::filesystem::file_size(path) - 5);
  bool damaged = false;
  const std::vector<KeyframeCloud> read = readAll(path, &damaged);
  EXPECT_TRUE(damaged);
  ASSERT_EQ(read.size(), 2u);  // the first two records are whole
  EXPECT_EQ(read[1].id, 1);
}

TEST(KeyframeCloudFile, OtherFilesAreRefusedByName) {
  const std::string path = tempPath("not_clouds.bin");
  std::ofstream(path) << "# .PCD v0.7\n";
  try {
    KeyframeCloudReader reader(path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
  EXPECT_THROW(KeyframeCloudReader(tempPath("missing.bin")), std::runtime_error);
  EXPECT_THROW(KeyframeCloudWriter("/nonexistent_dir/clouds.bin"), std::runtime_error);
}

}  // namespace
}  // namespace liosam
