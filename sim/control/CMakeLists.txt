# Flight control: the attitude loop and mixer (standing in for the autopilot), the linear MPC
# position controller with its disturbance observer, and the references it follows.
# The MPC's QP is solved by ALGLIB (Debian libalglib-dev, which ships an ALGLIBConfig.cmake
# that sets ALGLIB_LIB and ALGLIB_INCLUDE_DIRS but no imported target).
find_package(ALGLIB REQUIRED CONFIG)

add_library(dve_control
  attitude_controller.cc
  box_qp.cc
  disturbance_observer.cc
  flight_reference.cc
  handheld_path.cc
  linear_mpc.cc
  mixer.cc
  position_controller.cc)
target_include_directories(dve_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_control PUBLIC dve_core dve_scenario_config PRIVATE ${ALGLIB_LIB})
