dve_test(rotor_model_test rotor_model_test.cc LIBS dve_physics LABELS unit)
dve_test(mujoco_model_test mujoco_model_test.cc LIBS dve_physics LABELS component)
dve_test(plant_test plant_test.cc LIBS dve_physics LABELS component)
