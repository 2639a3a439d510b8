#pragma once

#include "estimator/core/config.h"

namespace dve {

/// The maps of an estimator run (sim/mapping): the D435 depth the estimator received, fused at
/// the estimated camera poses, and the noise-free depth fused at the true poses as the
/// reference. Defaults suit the paper's rooms: 5 cm voxels and the D435's reliable 6 m.
struct MappingConfig {
  bool enabled = true;        ///< build, score and write the maps (estimator runs only)
  double voxel_m = 0.05;      ///< edge of an OctoMap leaf voxel [m]
  double max_range_m = 6.0;   ///< depth (planar z) beyond this is not fused [m]
  /// Fuse every n-th camera frame. At 10 Hz and the rectangle's 0.5 m/s, frames 2 apart are
  /// 10 cm apart and overlap by over 95 %; every frame would double the cost for little.
  int frame_step = 2;

  template <class Archive>
  void Serialize(Archive& a) {
    a.Field("enabled", enabled);
    a.Field("voxel_m", voxel_m);
    a.Field("max_range_m", max_range_m);
    a.Field("frame_step", frame_step);
  }
  void Validate() const {
    // OctoMap's 16-bit keys span +/- 32768 voxels: 5 mm voxels still cover +/- 163 m.
    RequireInRange("voxel_m", voxel_m, 0.005, 1.0);
    RequireInRange("max_range_m", max_range_m, 0.1, 100.0);
    RequireInRange("frame_step", frame_step, 1, 1000);
  }
};

}  // namespace dve
