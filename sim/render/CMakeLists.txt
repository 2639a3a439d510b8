# Headless rendering: EGL context, RGB + metric depth renderer, lighting control.
add_library(dve_render egl_context.cc renderer.cc lighting.cc depth_image.cc onboard_camera.cc)
target_include_directories(dve_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_render PUBLIC dve_core dve_physics dve_scenario_config mujoco::mujoco
                      opencv_core opencv_imgproc PRIVATE OpenGL::EGL OpenGL::OpenGL)
