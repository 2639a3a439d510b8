cmake_minimum_required(VERSION 3.22)
project(dve_harness VERSION 0.1.0 LANGUAGES C CXX)

# dve-harness: simulation-in-the-loop test harness for navigation in degraded visual
# environments. Layout and dependency rules: README.md ("Folder map").

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(DVE_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
add_compile_options(-Wall -Wextra -Wpedantic)
if(DVE_WERROR)
  add_compile_options(-Werror)
endif()
include(cmake/dve_sanitizers.cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d)
find_package(yaml-cpp REQUIRED)
find_package(mujoco REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(octomap REQUIRED)
find_package(nanoflann REQUIRED)

include(cmake/dve_testing.cmake)
include(cmake/dve_dependency_rules.cmake)
enable_testing()

# One library per folder; a folder joins the build once it holds real code (its own
# CMakeLists.txt). The order follows the one-way dependency chain
# tools -> sim/* -> estimator -> estimator/core.
set(DVE_LIBRARY_FOLDERS
  estimator/core
  estimator/features
  estimator/filter
  estimator
  sim/random
  sim/output
  sim/scenario
  sim/physics
  sim/render
  sim/sensors
  sim/control
  sim/world
  sim/loop
  sim/eval
  sim/mapping
  sim/run
  sim/dataset
  sim/study
  tools)
foreach(folder IN LISTS DVE_LIBRARY_FOLDERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
add_subdirectory(tests)
dve_checked_tests_target()

dve_check_estimator_dependencies()
