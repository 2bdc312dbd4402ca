#pragma once
// Loop closure (paper Sec. III-E): candidates for the newest keyframe, verified by
// registering its features to the candidate's neighbourhood, turned into a relative-pose
// factor with a covariance from the registration.
//
// Candidates, verified in this order until one is accepted:
//  (a) Distance: the nearest keyframe (current graph estimate) within search_radius that is
//      older than time_diff (LIO-SAM's rule). Guess: the query's current estimate.
//  (b) Scan Context (scan_context.hpp), when it names another keyframe: loops after a drift
//      larger than the radius (where (a) finds nothing, or a wrong place nearby). Guess: at
//      the match's position, turned by the Scan Context yaw, with the query's own roll and
//      pitch.
// Verification: a temporary registration::LocalMap (unbounded) of the match's +-search_num
// neighbours older than time_diff, at their graph poses (searchable within coarse_radius).
// The query's edges and planes are registered in two stages: coarse (map neighbours up to
// coarse_radius away, residuals up to that, for guesses metres off), then the odometry's
// fine matcher (1 m, as LIO-SAM). The result is accepted when ALL hold:
//  - the fine stage converged;                                                (NotConverged)
//  - matched features >= max(min_correspondences, min_inlier_ratio x features); (Correspondences)
//  - fitness (rms point-to-line/plane distance, m) <= max_fitness. LIO-SAM's
//    historyKeyframeFitnessScore 0.3 is a mean SQUARED ICP distance over all points; our
//    rms is over matched features only, so max_fitness = fitness_score / 3 = 0.1 m;  (Fitness)
//  - first (the cause of whatever else fails), every translation measured: the smallest
//    eigenvalue of the translation block of the fine stage's unweighted normal matrix
//    (registration::Degeneracy, first iteration) per matched feature
//    >= min_translation_per_correspondence.                                      (WeakTranslation)
//    Along a unit direction v it is the mean squared component of the matched normals along
//    v: where the geometry has nothing along v it is the tilt of normals fitted to noisy
//    neighbours (0.002-0.005 along the simulator's corridor), along a real but weak
//    direction 0.04-0.07 (the park's trail; its loops at the start spot: 0.042-0.067, all
//    within 0.11 m of ground truth). LIO-SAM's absolute threshold 100 on the same matrix counts
//    correspondences, not geometry: it flagged 1188 of 1189 park scans and every park loop.
//  - a second registration from a guess perturbed by (perturb_translation,
//    perturb_rotation) lands within consistency_translation / consistency_rotation of the
//    first: the solution is a stable attractor, not a local fit;                (Inconsistent)
//  - the correction it implies to the query's current estimate is plausible for the path
//    travelled since the match: translation <= max_correction + correction_per_metre x path,
//    rotation <= max_rotation + rotation_per_metre x path.                      (Implausible)
// Both stages solve every direction (no projection of the update): held at the guess along
// directions below LIO-SAM's threshold, the solve turned the query to absorb the guess's
// offset instead (park's return to its start: 3.5 m held, rotations 6-23 deg wrong).
// Factor: T_match_query (IMU frames) and the registration information, scaled by
// information_scale (residuals of one scan are correlated), propagated with
// relativeInformation and clamped.
// Runs where the caller calls it (global_graph.hpp: every LoopConfig::frequency seconds of
// stream time); deterministic.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "liosam/core/config.hpp"
#include "liosam/graph/information.hpp"
#include "liosam/graph/scan_context.hpp"
#include "liosam/odometry/lidar_inertial_odometry.hpp"
#include "liosam/registration/scan_matcher.hpp"

namespace liosam::graph {

struct LoopClosureParams {
  double search_radius = 15.0;  // m   (LoopConfig)
  double time_diff = 30.0;      // s   (LoopConfig)
  int search_num = 12;          //     (LoopConfig)
  bool scan_context = true;     //     (LoopConfig)
  ScanContextParams scan_context_params;
  double coarse_radius = 2.5;   // m, neighbour distance of the coarse stage
  int coarse_iterations = 10;
  int fine_iterations = 15;     // (otherwise the odometry's matcher)
  int min_correspondences = 100;
  double min_inlier_ratio = 0.3;
  double max_fitness = 0.1;     // m (LoopConfig::fitness_score / 3)
  double min_translation_per_correspondence = 0.01;  // see the header comment
  double perturb_translation = 0.5;  // m
  double perturb_rotation = 0.05;    // rad
  double consistency_translation = 0.05;  // m
  double consistency_rotation = 0.005;    // rad
  double max_correction = 1.0;             // m
  double correction_per_metre = 0.05;      // (5 % of the path: ~20x a good LIO's drift)
  double max_rotation = 0.05;              // rad
  double rotation_per_metre = 1e-3;        // rad/m (0.06 deg/m: ~20x a good LIO's yaw drift)
  /// Of the registration information (MatcherParams::point_sigma 5 cm). Calibrated on the 22
  /// loops of full-length LIO-SAM park, campus and drive, all right: at 0.01 their errors
  /// against ground truth had a mean Mahalanobis^2 (6 dof, expected 6) of 0.4 / 1.0 / 0.9, the
  /// translation errors 0.38 / 0.28 / 0.24 x the predicted sigma (pooled 0.35: x8.3 in
  /// information; 6 / 0.8 = 7.5 from Mahalanobis): x8.
  double information_scale = 0.08;
  InformationBounds bounds;
  registration::MatcherParams matcher;     // degeneracy_threshold is forced to 0
  registration::LocalMapParams map;
};

LoopClosureParams loopClosureParamsFrom(const Config& config);

enum class LoopSource { Distance, ScanContext };

enum class LoopRejection {
  NotConverged, Correspondences, Fitness, WeakTranslation, Inconsistent, Implausible, Count
};
const char* toString(LoopRejection reason);

struct LoopCounters {
  std::size_t checks = 0;  // keyframes searched
  std::size_t distance_candidates = 0, scan_context_candidates = 0;
  std::size_t accepted = 0;
  std::array<std::size_t, static_cast<std::size_t>(LoopRejection::Count)> rejected{};
  std::size_t candidates() const { return distance_candidates + scan_context_candidates; }
  std::size_t rejectedTotal() const;
  std::string summary() const;
};

struct LoopCandidate {
  LoopSource source = LoopSource::Distance;
  int query = 0, match = 0;
  Pose T_world_lidar_guess = Pose::Identity();  // of the query
};

/// A verified loop: a relative-pose factor from `match` to `query`.
struct LoopConstraint {
  LoopSource source = LoopSource::Distance;
  int match = 0, query = 0;
  Pose T_match_query = Pose::Identity();  // T_world_imu frames
  Matrix6d information = Matrix6d::Identity();  // tangent of between_factor.hpp
  double fitness = 0.0;
  int correspondences = 0;
};

class LoopDetector {
 public:
  explicit LoopDetector(const LoopClosureParams& params = {});

  /// Records the keyframe's descriptor (keyframes must come in id order).
  void addKeyframe(const odometry::Keyframe& keyframe);

  /// Searches and verifies a loop for keyframe `query`. `poses` are the graph's current
  /// T_world_imu of all keyframes, `path` the cumulative path length at each (m).
  std::optional<LoopConstraint> detect(int query, const std::vector<odometry::Keyframe>& keyframes,
                                       const std::vector<Pose>& poses,
                                       const std::vector<double>& path);

  /// The distance candidate, then the Scan Context one (when it is another keyframe).
  std::vector<LoopCandidate> findCandidates(int query, const std::vector<odometry::Keyframe>& keyframes,
                                            const std::vector<Pose>& poses) const;
  /// The constraint, or the reason for rejecting the candidate.
  std::optional<LoopConstraint> verify(const LoopCandidate& candidate,
                                       const std::vector<odometry::Keyframe>& keyframes,
                                       const std::vector<Pose>& poses, const std::vector<double>& path,
                                       LoopRejection* reason) const;

  const LoopCounters& counters() const { return counters_; }
  const LoopClosureParams& params() const { return params_; }

 private:
  registration::RegistrationResult registerTwoStage(const registration::LocalMap& map,
                                                    const odometry::Keyframe& query,
                                                    const Pose& guess) const;

  LoopClosureParams params_;
  ScanContextDatabase scan_contexts_;
  LoopCounters counters_;
};

}  // namespace liosam::graph
