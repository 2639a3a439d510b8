dve_test(box_qp_test box_qp_test.cc LIBS dve_control LABELS unit)
dve_test(linear_mpc_test linear_mpc_test.cc LIBS dve_control LABELS unit)
