#include "liosam/output/progress_bar.hpp"

#include <algorithm>

#include <unistd.h>
#include <fmt/format.h>

namespace liosam {

ProgressBar::ProgressBar(std::string label, double total, bool quiet, std::FILE* out)
    : label_(std::move(label)), total_(std::max(total, 1e-9)), quiet_(quiet), out_(out),
      tty_(isatty(fileno(out)) != 0), start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

std::string ProgressBar::line(double done, const std::string& note) const {
  const double fraction = std::clamp(done / total_, 0.0, 1.0);
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rtf = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rtf > 0.0 ? (total_ - done) / rtf : 0.0;
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(fraction * kWidth);
  const std::string bar = std::string(filled, '#') + std::string(kWidth - filled, '.');
  return fmt::format("{} [{}] {:5.1f}%  {:.0f}s elapsed  ETA {:.0f}s  {:.1f}x real time{}{}",
                     label_, bar, 100.0 * fraction, elapsed, eta, rtf, note.empty() ? "" : "  ",
                     note);
}

void ProgressBar::update(double done, const std::string& note) {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  if (tty_) {
    if (now - last_draw_ < std::chrono::milliseconds(100)) return;
    last_draw_ = now;
    fmt::print(out_, "\r{}\033[K", line(done, note));
    std::fflush(out_);
    return;
  }
  const int decile = static_cast<int>(10.0 * std::clamp(done / total_, 0.0, 1.0));
  if (decile == last_decile_) return;
  last_decile_ = decile;
  fmt::print(out_, "{}\n", line(done, note));
  std::fflush(out_);
}

void ProgressBar::finish(const std::string& note) {
  if (quiet_) return;
  fmt::print(out_, tty_ ? "\r{}\033[K\n" : "{}\n", line(total_, note));
  std::fflush(out_);
}

}  // namespace liosam
