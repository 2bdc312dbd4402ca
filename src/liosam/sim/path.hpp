#pragma once
// Planar paths made of straight lines and circular arcs (a polyline with rounded corners) and a
// time law along them (accelerate from rest, respect speed and lateral-acceleration limits,
// stop at the end). Scenarios sample these to place the control points of the trajectory.
#include <vector>

#include "liosam/core/types.hpp"

namespace liosam::sim {

using Vec2 = Eigen::Vector2d;

struct PathState {
  Vec2 xy = Vec2::Zero();
  double heading = 0.0;     // rad, continuous (not wrapped)
  double curvature = 0.0;   // 1/m, positive turning left
  double speed_limit = 0.0; // m/s of the segment
};

class Path {
 public:
  /// A polyline through `vertices` with corners rounded by arcs of `corner_radius` (shrunk
  /// where the edges are too short). `speeds[i]` is the limit on edge i (one value for all
  /// edges if size 1). Closed paths start and end at the middle of the first edge, with the
  /// same heading, so the start is revisited.
  static Path polyline(const std::vector<Vec2>& vertices, double corner_radius,
                       const std::vector<double>& speeds, bool closed);

  PathState at(double s) const;  // s is clamped to [0, length]
  double length() const { return total_; }
  bool empty() const { return segments_.empty(); }

 private:
  struct Segment {
    Vec2 start;
    double heading;    // at start
    double length;
    double curvature;  // 0 for a straight
    double speed;
  };
  void add(double length, double curvature, double speed);

  std::vector<Segment> segments_;
  std::vector<double> starts_;  // arc length at each segment start
  double total_ = 0.0;
};

/// Arc length as a function of time: at rest until `t_start`, then along the path with
/// |acceleration| <= a_long, v <= speed_limit and v^2 |curvature| <= a_lat, at rest at the end.
class TimeLaw {
 public:
  TimeLaw() = default;
  TimeLaw(const Path& path, double t_start, double a_long, double a_lat);
  double arcLength(double t) const;
  double startTime() const { return t_start_; }
  double endTime() const;  // when the path end is reached

 private:
  double t_start_ = 0.0;
  std::vector<double> s_, t_;  // samples of s and the time it is reached (from t_start)
};

}  // namespace liosam::sim
