dve_test(dve_cli_test dve_cli_test.cc LABELS unit)
target_compile_definitions(dve_cli_test PRIVATE DVE_BINARY="$<TARGET_FILE:dve>")
add_dependencies(dve_cli_test dve)
