#pragma once
// A self-contained SVG picture of an evaluation: top view (x-y) of the ground truth and the
// aligned estimate, and below it the translation error over time. Written by hand, no
// plotting library; long trajectories are thinned to at most a few thousand vertices.
#include <string>

#include "liosam/eval/evaluate.hpp"

namespace liosam::eval {

std::string svgPlot(const Result& result, const std::string& title);

/// Writes svgPlot to `path`; throws std::runtime_error naming the path on failure.
void writeSvg(const Result& result, const std::string& path, const std::string& title);

}  // namespace liosam::eval
