# Tests mirror the source tree: tests/<folder>/ holds the tests of <folder>/ and joins the build
# with it. Declare each test with one dve_test(...) line (cmake/dve_testing.cmake).
add_library(dve_test_utilities INTERFACE)
target_include_directories(dve_test_utilities INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(dve_test_utilities INTERFACE Eigen3::Eigen)

foreach(folder IN LISTS DVE_LIBRARY_FOLDERS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()

# The include rule of cmake/dve_dependency_rules.cmake, checked both ways: the real estimator
# passes, and a fixture that includes <mujoco/mujoco.h> is rejected.
add_test(NAME estimator_dependency_check_passes
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/estimator
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_estimator_sources.cmake)
add_test(NAME estimator_dependency_check_rejects_mujoco
         COMMAND ${CMAKE_COMMAND}
                 -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/dependency_check/forbidden_include
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_estimator_sources.cmake)
set_tests_properties(estimator_dependency_check_passes PROPERTIES LABELS unit)
set_tests_properties(estimator_dependency_check_rejects_mujoco PROPERTIES LABELS unit
                     PASS_REGULAR_EXPRESSION "forbidden includes:.*uses_mujoco.h")
