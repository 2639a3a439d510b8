# Usage: cmake -DSOURCE_DIR=<dir> -P check_estimator_sources.cmake
# Fails (non-zero exit) when a C++ file under SOURCE_DIR includes a MuJoCo, EGL/OpenGL or
# yaml-cpp header. Comments are not parsed: an #include line is an #include line.
if(NOT DEFINED SOURCE_DIR OR NOT IS_DIRECTORY "${SOURCE_DIR}")
  message(FATAL_ERROR "check_estimator_sources: SOURCE_DIR '${SOURCE_DIR}' is not a folder")
endif()
file(GLOB_RECURSE sources "${SOURCE_DIR}/*.h" "${SOURCE_DIR}/*.hpp" "${SOURCE_DIR}/*.cc"
     "${SOURCE_DIR}/*.cpp")
set(forbidden_pattern "^[ \t]*#[ \t]*include[ \t]*[<\"](mujoco/|EGL/|GL/|GLES[0-9]*/|yaml-cpp/)")
set(violations "")
foreach(source IN LISTS sources)
  file(STRINGS "${source}" lines REGEX "#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "${forbidden_pattern}")
      string(APPEND violations "\n  ${source}: ${line}")
    endif()
  endforeach()
endforeach()
if(violations)
  message(FATAL_ERROR
    "the estimator must build with Eigen and OpenCV only; forbidden includes:${violations}")
endif()
