dve_test(clock_test clock_test.cc LIBS dve_loop LABELS unit)
dve_test(closed_loop_test closed_loop_test.cc LIBS dve_loop dve_scenario LABELS scenario)
dve_test(attitude_response_test attitude_response_test.cc LIBS dve_loop LABELS component)
dve_test(track_audit_test track_audit_test.cc LIBS dve_loop LABELS unit)
