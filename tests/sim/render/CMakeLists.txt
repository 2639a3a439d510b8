dve_test(egl_context_test egl_context_test.cc LIBS dve_render LABELS component)
# The same test with no EGL vendor library: the failure must name the EGL code and the fix.
add_test(NAME egl_context_failure_test COMMAND egl_context_test
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(egl_context_failure_test PROPERTIES LABELS component ENVIRONMENT
  "__EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent/dve_no_vendor.json;DVE_EXPECT_EGL_FAILURE=1")
dve_test(renderer_test renderer_test.cc LIBS dve_render opencv_imgproc LABELS component)
dve_test(dark_room_test dark_room_test.cc LIBS dve_render opencv_imgproc opencv_features2d LABELS component)
dve_test(flight_arena_test flight_arena_test.cc LIBS dve_render opencv_imgproc opencv_features2d LABELS component)
dve_test(onboard_camera_test onboard_camera_test.cc LIBS dve_render dve_sensors LABELS component)
