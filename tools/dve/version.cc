#include <mujoco/mujoco.h>

#include <opencv2/core/version.hpp>
#include <string>

#include "dve/build_info.h"
#include "tools/dve/commands.h"

namespace dve::cli {

std::string VersionText() {
  return std::string("dve ") + DVE_VERSION + "\n" +
         "git " + DVE_GIT_HASH + "\n" +
         "MuJoCo " + mj_versionString() + "\n" +
         "OpenCV " + CV_VERSION;
}

}  // namespace dve::cli
