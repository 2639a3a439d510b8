#include "tools/dve/progress_display.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace dve::cli {
namespace {

std::string Duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long s = std::lround(seconds);
  char text[32];
  if (s >= 3600) {
    std::snprintf(text, sizeof text, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(text, sizeof text, "%ldm%02lds", s / 60, s % 60);
  }
  return text;
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::string label, std::string unit, double plain_every)
    : label_(std::move(label)),
      unit_(std::move(unit)),
      plain_every_(plain_every),
      next_plain_(plain_every),
      terminal_(::isatty(STDERR_FILENO) == 1) {}

void ProgressDisplay::Update(double done, double total, double wall_s, const std::string& note) {
  const double fraction = total > 0.0 ? std::clamp(done / total, 0.0, 1.0) : 1.0;
  const double eta_s = done > 0.0 ? wall_s * (total - done) / done : NAN;
  char counts[96];
  std::snprintf(counts, sizeof counts, "%.0f/%.0f %s", done, total, unit_.c_str());
  const std::string tail =
      std::string(counts) + (note.empty() ? "" : ", " + note) + ", ETA " + Duration(eta_s);
  if (terminal_) {
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    std::fprintf(stderr, "\r%s [%s%s] %3.0f%% %s\033[K", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                 100.0 * fraction, tail.c_str());
    drawn_ = true;
  } else if (done >= next_plain_ || (done >= total && !total_printed_)) {
    std::fprintf(stderr, "%s: %s\n", label_.c_str(), tail.c_str());
    while (next_plain_ <= done) next_plain_ += plain_every_;
    total_printed_ = done >= total;
  }
  std::fflush(stderr);
}

void ProgressDisplay::Finish() {
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

}  // namespace dve::cli
