// Fixture for the estimator dependency check (tests/CMakeLists.txt): an estimator header that
// includes MuJoCo must be rejected. Never compiled.
#pragma once
#include <mujoco/mujoco.h>
