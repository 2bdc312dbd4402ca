#pragma once
// Scan-to-map registration (LIO-SAM's scan2MapOptimization, paper Sec. III-C): the scan's
// edge and planar features (lidar frame) are registered to a LocalMap by Gauss-Newton on
// SE(3) in double, starting from a guess of T_world_lidar (the IMU prediction).
// Each iteration re-associates the features at the current pose (correspondence.hpp),
// builds H = sum w J^T J and g = sum w J^T r, and applies the step
//   dx = -(I - P) H^+ g,   T <- (t + dp, R Exp(dtheta)),
// where P projects onto the directions found degenerate at the first iteration
// (degeneracy.hpp, applied to the unweighted sum J^T J). Stops when |dp| and |dtheta| are below the tolerances (converged) or
// after max_iterations; gives up (converged = false, pose of the last successful step) when
// fewer than min_correspondences are found.
#include <optional>

#include "liosam/core/config.hpp"
#include "liosam/core/types.hpp"
#include "liosam/registration/correspondence.hpp"
#include "liosam/registration/degeneracy.hpp"
#include "liosam/registration/local_map.hpp"

namespace liosam::registration {

struct MatcherParams {
  AssociationParams association;
  int max_iterations = 30;            // MappingConfig::max_iterations
  int min_correspondences = 50;       // LIO-SAM
  double degeneracy_threshold = 100;  // eigenvalue of H (LIO-SAM)
  double translation_tolerance = 1e-4;  // m
  double rotation_tolerance = 1e-4;     // rad
  double point_sigma = 0.05;  // m, standard deviation of one residual, scales `information`
  /// findWeakTranslation's threshold at the first iteration (0: no test) and whether the
  /// solve then holds the guess along those directions (Gauss-Newton restricted to the
  /// other ones, so the rotations are solved at the guessed translation).
  double weak_translation_per_correspondence = 0.0;
  bool hold_weak_translation = false;
  /// When a weak translation is held: the association used from the first iteration on
  /// (unset: `association`). Rotations and the other translations are then measured against
  /// a chain of keyframes with nothing else to reference them (no gravity along an axis the
  /// IMU carries), so a bias in the matched planes accumulates from keyframe to keyframe.
  std::optional<AssociationParams> held_association;
};

MatcherParams matcherParamsFrom(const Config& config);

struct RegistrationResult {
  Pose T_world_lidar = Pose::Identity();
  /// sum_i w_i J_i^T J_i / point_sigma^2 at the returned pose (with the last associations),
  /// tangent order [dp, dtheta] of T_world_lidar with T <- (t + dp, R Exp(dtheta)): dp in
  /// world axes, dtheta in lidar axes. Zero when no step was made.
  Matrix6d information = Matrix6d::Zero();
  bool converged = false;
  int iterations = 0;  // Gauss-Newton steps taken
  int edge_correspondences = 0;
  int plane_correspondences = 0;
  double fitness = 0.0;  // rms point-to-line/plane distance (m, unweighted) at the pose
  long map_searches = 0;  // knn searches made (the other point updates reused neighbours)
  /// From the unweighted normal matrix sum J^T J of the first iteration (same tangent as
  /// `information`). Unweighted so that the test measures the geometry of the matched
  /// features, not how far the guess is from the solution (the robust weights of a poor
  /// guess are small everywhere); with LIO-SAM's threshold 100 a direction needs roughly
  /// the constraint of 100 well-aligned unit residual rows.
  Degeneracy degeneracy;
  /// Translations the scan does not measure (first iteration; see MatcherParams).
  WeakTranslation weak_translation;
};

RegistrationResult registerScan(const LocalMap& map, const PointCloud& edges_lidar,
                                const PointCloud& planes_lidar, const Pose& T_world_lidar_guess,
                                const MatcherParams& params = {});

/// H, g and the sum of squared residuals of correspondences at pose T_world_lidar.
struct NormalEquations {
  Matrix6d H = Matrix6d::Zero();             // sum w J^T J
  Matrix6d H_unweighted = Matrix6d::Zero();  // sum J^T J (degeneracy test), if asked for
  Vector6d g = Vector6d::Zero();
  double squared_residuals = 0.0;  // unweighted
};
NormalEquations buildNormalEquations(const Correspondences& correspondences,
                                     const Pose& T_world_lidar, bool with_unweighted);

/// (t + dp, R Exp(dtheta)) for tangent [dp, dtheta].
Pose applyIncrement(const Pose& T, const Vector6d& increment);

}  // namespace liosam::registration
