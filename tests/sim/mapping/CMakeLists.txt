dve_test(map_error_test map_error_test.cc LIBS dve_mapping LABELS unit)
dve_test(occupancy_map_test occupancy_map_test.cc LIBS dve_mapping LABELS unit)
dve_test(box_room_map_test box_room_map_test.cc LIBS dve_mapping dve_render LABELS component)
