#pragma once
// Ground heightfield z = h(x, y) of the simulated world (z up): smooth undulation (a sum of
// plane waves) plus small bumps (value noise), optionally flattened inside rectangles (a
// corridor floor). Rays are intersected by Lipschitz-bounded ray marching with bisection.
#include <cstdint>
#include <optional>
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::sim {

struct TerrainParams {
  double hill_amplitude = 1.0;     // m, total amplitude of the long waves
  double hill_wavelength = 80.0;   // m, mean wavelength of the long waves
  double bump_amplitude = 0.04;    // m, small bumps
  double bump_cell = 1.0;          // m, lattice spacing of the bumps
  double base_height = 0.0;        // m
};

/// A rectangle (centre, yaw, half sizes) inside which the ground is flat at `height`, with a
/// smooth transition of width `margin` around it.
struct FlatZone {
  double cx = 0.0, cy = 0.0, yaw = 0.0;
  double half_length = 1.0, half_width = 1.0;
  double margin = 5.0;
  double height = 0.0;
};

class Terrain {
 public:
  Terrain() : Terrain(TerrainParams{}, 0) {}
  Terrain(const TerrainParams& params, std::uint64_t seed);

  /// Height of the ground with bumps.
  double height(double x, double y) const;
  /// Height without the small bumps (what a wheelbase or a walker's stride feels).
  double smoothHeight(double x, double y) const;
  /// Upward unit normal of the ground with bumps (central differences).
  Vec3 normal(double x, double y) const;
  /// Flattens the ground in a rectangle; `zone.height` is used as given.
  void addFlatZone(const FlatZone& zone);

  /// Ray parameter of the first ground crossing of origin + t * dir (dir unit) in (0, t_max],
  /// or nullopt. An origin below the ground gives nullopt.
  std::optional<double> intersect(const Vec3& origin, const Vec3& dir, double t_max) const;

  /// Precomputes upper bounds of the height over square cells covering the rectangle, so
  /// rays skip the cells they pass above (a big saving for near-horizontal rays).
  void buildHeightBounds(double x0, double y0, double x1, double y1, double cell = 8.0);

  /// Bound of |grad h|, used for safe marching steps.
  double slopeBound() const { return slope_bound_; }
  double minHeight() const { return min_height_; }
  double maxHeight() const { return max_height_; }

 private:
  struct Wave {
    double kx, ky, amplitude, phase;
  };
  double naturalSmooth(double x, double y) const;
  double bumps(double x, double y) const;
  double flatten(double x, double y, double natural) const;
  /// Upper bound of the height in the cell containing (x, y) (global bound outside).
  double cellMax(int i, int j) const;
  /// Marches [t0, t1] of the ray; returns the crossing or nullopt.
  std::optional<double> march(const Vec3& o, const Vec3& d, double t0, double t1,
                              double descent) const;
  void updateBounds();

  TerrainParams params_;
  std::uint64_t seed_;
  std::vector<Wave> waves_;
  std::vector<FlatZone> zones_;
  double slope_bound_ = 0.0;
  double smooth_slope_bound_ = 0.0;  // of smoothHeight
  // Height bounds grid (empty until buildHeightBounds).
  double bx0_ = 0.0, by0_ = 0.0, bcell_ = 1.0;
  int bnx_ = 0, bny_ = 0;
  std::vector<float> bmax_;
  double min_height_ = 0.0;
  double max_height_ = 0.0;
};

}  // namespace liosam::sim
