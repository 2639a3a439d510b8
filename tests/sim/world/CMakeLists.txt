dve_test(room_generator_test room_generator_test.cc
         LIBS dve_world dve_physics dve_render opencv_imgproc opencv_features2d LABELS component)
