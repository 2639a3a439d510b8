// Fuzz target of `dve score`'s trajectory readers (DVE_FUZZ_FORMAT: kTum or kEuroc, one target
// each) and of the scoring behind them. A file either reads or is refused with a
// std::runtime_error naming the line; what reads must be finite, unit-quaternion and in time
// order. It is then scored against itself, which may refuse it (std::invalid_argument: too few
// or degenerate poses) but must not crash.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "sim/eval/score.h"
#include "sim/eval/trajectory.h"

namespace {

bool WellFormed(const dve::eval::Trajectory& trajectory) {
  for (std::size_t i = 0; i < trajectory.size(); ++i) {
    const dve::eval::StampedPose& pose = trajectory[i];
    if (!pose.p_WB.allFinite() || std::fabs(pose.q_WB.norm() - 1.0) > 1e-9) return false;
    if (i > 0 && pose.t < trajectory[i - 1].t) return false;
  }
  return !trajectory.empty();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
  constexpr dve::eval::TrajectoryFormat kFormat = dve::eval::TrajectoryFormat::DVE_FUZZ_FORMAT;
  dve::eval::Trajectory trajectory;
  try {
    trajectory = dve::eval::ParseTrajectory(in, "fuzz", kFormat);
  } catch (const std::runtime_error&) {
    return 0;
  }
  if (!WellFormed(trajectory)) std::abort();
  dve::eval::ScoreOptions options;
  options.alignment = dve::eval::Alignment::kPosYaw;
  try {
    dve::eval::ScoreTrajectories(trajectory, trajectory, options);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
