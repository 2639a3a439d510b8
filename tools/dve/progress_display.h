#pragma once

#include <cstdio>
#include <string>

namespace dve::cli {

/// Progress of a long job on stderr: on a terminal one line redrawn in place (a bar, the count,
/// the rate and the time left); otherwise a plain line every `plain_every` units, so logs stay
/// readable.
class ProgressDisplay {
 public:
  /// `unit` names what is counted ("s simulated", "runs").
  ProgressDisplay(std::string label, std::string unit, double plain_every);
  /// `done` of `total` after `wall_s` seconds; `note` is appended (e.g. "2.3x real time").
  void Update(double done, double total, double wall_s, const std::string& note = "");
  /// Ends the redrawn line, if any.
  void Finish();

 private:
  std::string label_, unit_;
  double plain_every_;
  double next_plain_ = 0.0;
  bool terminal_;
  bool drawn_ = false;
  bool total_printed_ = false;
};

}  // namespace dve::cli
