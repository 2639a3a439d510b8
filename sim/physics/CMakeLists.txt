# MuJoCo plant: model/data ownership and loading, rotor lag, stepping and ground truth.
# MuJoCo is PUBLIC: the plant hands its model and data to the renderer.
add_library(dve_physics mujoco_model.cc rotor_model.cc plant.cc)
target_include_directories(dve_physics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_physics PUBLIC dve_core mujoco::mujoco Eigen3::Eigen)
