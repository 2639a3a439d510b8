#include "sim/sensors/bias_instability.h"

#include <cmath>
#include <utility>

#include "sim/sensors/ziggurat_normal.h"

namespace dve {

BiasInstability::BiasInstability(double stability, double noise_density, double random_walk,
                                 double dt_s, RandomStream stream)
    : stream_(std::move(stream)) {
  component_variance_ = FlickerComponentVariance(stability, noise_density, random_walk);
  if (component_variance_ == 0.0) return;
  const double sigma = std::sqrt(component_variance_);
  for (std::size_t i = 0; i < kComponents; ++i) {
    decay_[i] = std::exp(-dt_s / kFlickerTimeConstants_s[i]);
    innovation_[i] = sigma * std::sqrt(1.0 - decay_[i] * decay_[i]);
    for (int axis = 0; axis < 3; ++axis) state_[i][axis] = sigma * ZigguratNormal(stream_);
  }
}

Eigen::Vector3d BiasInstability::Next() {
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();
  if (component_variance_ == 0.0) return bias;
  for (std::size_t i = 0; i < kComponents; ++i) {
    for (int axis = 0; axis < 3; ++axis) {
      state_[i][axis] = decay_[i] * state_[i][axis] + innovation_[i] * ZigguratNormal(stream_);
    }
    bias += state_[i];
  }
  return bias;
}

}  // namespace dve
