#pragma once
// Synthetic scenes for the registration tests and benchmark (not part of the library): a
// street of box-shaped buildings on a wavy ground with poles, or a featureless corridor,
// scanned by a VLP-16-like sensor (16 beams -15..15 deg, 0.2 deg azimuth, 2 cm range noise).
// Points on poles and within 8 cm of a vertical box edge are edge features, the others
// planar features; as in LIO-SAM the planes are downsampled at 0.4 m and the edges at 0.2 m.
#include <cstdint>
#include <vector>

#include "liosam/core/types.hpp"
#include "liosam/registration/local_map.hpp"
#include "liosam/registration/point_cloud.hpp"

namespace liosam::registration::test_scene {

struct Box {
  Eigen::Vector3d lo, hi;
};

struct Pole {
  Eigen::Vector2d center;
  double radius = 0.1;
  double height = 5.0;  // above the ground base
};

struct Scene {
  std::vector<Box> boxes;
  std::vector<Pole> poles;
  double ground_z = -1.8;     // ground base height in the world frame
  double ground_wave = 0.0;   // amplitude of the ground's undulation (m)
  double max_range = 60.0;
};

/// Street along +x: buildings on both sides with gaps and varied setbacks, poles, wavy ground.
Scene street();
/// Corridor along x: walls at y = +-2 m and a flat floor, nothing that fixes x.
Scene corridor();

struct Features {
  PointCloud edges;
  PointCloud planes;
};

struct ScanOptions {
  double range_noise = 0.02;  // m, standard deviation along the ray
  double edge_leaf = 0.2;     // m, downsampling of the edge features
  double plane_leaf = 0.4;    // m, downsampling of the planar features
};

/// One scan of the scene from T_world_lidar, features in the lidar frame.
Features scan(const Scene& scene, const Pose& T_world_lidar, std::uint32_t seed,
              const ScanOptions& options = {});

/// Sensor poses along the street / corridor: x = start + i * step, gentle yaw and height.
Pose poseAlong(double x);

/// A LocalMap of `count` keyframes scanned at poseAlong(first_x + i), world frame.
LocalMap mapAlong(const Scene& scene, double first_x, int count,
                  const LocalMapParams& params = {}, const ScanOptions& options = {});

/// T * (dp, Exp(dtheta)) with dp of norm `translation` and dtheta of norm `rotation` along
/// fixed, non-axis-aligned directions.
Pose perturb(const Pose& T, double translation, double rotation);

}  // namespace liosam::registration::test_scene
