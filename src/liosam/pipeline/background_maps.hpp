#pragma once
// BackgroundMaps: the three saved maps (full cloud, edges, planes; WorldMap) built on a thread
// of their own while the run goes, each keyframe added as it is made, at the pose the graph
// gives it then. At the end they are used only if no keyframe has moved since (no loop or GPS
// correction), so they are bit for bit the maps built at the end from the final poses (same
// clouds, same poses, same order); otherwise the caller builds them from the final poses.
//
// Why: building the maps after the last scan took 1.0-1.1 s of a 10 s run on the 3-minute
// drive (12.7 million points), on one core while the other had little left to do. During the
// run the second core has slack: the reading thread uses about a third of it.
//
// Once stop() is called (the graph moved the keyframes) the thread drops what it has built and
// takes no more keyframes, so a run with corrections pays nothing but the copies made so far.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/output/pcd_file.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::pipeline {

struct SavedMaps {
  std::vector<MapPoint> cloud, edges, planes;
};

class BackgroundMaps {
 public:
  /// `leaf` as WorldMap's (m); clouds are given in the lidar frame.
  BackgroundMaps(double leaf, const Pose& T_imu_lidar);
  ~BackgroundMaps();
  BackgroundMaps(const BackgroundMaps&) = delete;
  BackgroundMaps& operator=(const BackgroundMaps&) = delete;

  /// Keyframe `id` (the next one: 0, 1, 2, ...) at T_world_imu; ignored once stopped.
  void add(int id, const Pose& T_world_imu, registration::PointCloud cloud,
           registration::PointCloud edges, registration::PointCloud planes);
  /// The poses have moved: what was built is dropped and nothing more is taken.
  void stop();
  /// Waits for the thread and returns the maps if every one of `final_poses` (T_world_imu by
  /// id) is exactly the pose its keyframe was added with, and every keyframe was added;
  /// otherwise nothing (the maps are then to be built from the final poses).
  std::optional<SavedMaps> finish(const std::vector<Pose>& final_poses);

 private:
  struct Item {
    int id;
    Pose T_world_imu;
    registration::PointCloud cloud, edges, planes;
  };
  void work();

  double leaf_;
  Pose T_imu_lidar_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Item> queue_;
  bool stopped_ = false;  // guarded by mutex_
  bool closed_ = false;   // guarded by mutex_: no more items
  bool failed_ = false;   // set by the thread (an exception while adding)
  std::vector<Pose> poses_;  // the pose each keyframe was added with, by id (thread's own)
  SavedMaps maps_;           // the thread's result
  std::thread thread_;
};

}  // namespace liosam::pipeline
