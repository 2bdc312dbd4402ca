#pragma once
// A terminal progress bar for long runs: fraction done, elapsed wall time, ETA and the
// real-time factor (stream seconds processed per wall second). On a terminal it redraws one
// line at most 10 times a second; otherwise (logs, CI) it prints a line every 10 %.
#include <chrono>
#include <cstdio>
#include <string>

namespace liosam {

class ProgressBar {
 public:
  /// `total` is the stream duration in seconds; `quiet` draws nothing.
  ProgressBar(std::string label, double total, bool quiet, std::FILE* out = stderr);
  /// `done` stream seconds processed so far; `note` is shown after the numbers.
  void update(double done, const std::string& note = "");
  void finish(const std::string& note = "");

 private:
  std::string line(double done, const std::string& note) const;
  std::string label_;
  double total_;
  bool quiet_;
  std::FILE* out_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  int last_decile_ = -1;
};

}  // namespace liosam
