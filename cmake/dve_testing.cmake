# dve_test(<name> <source>... LIBS <lib>... LABELS <label>...)
#
# Declares one GoogleTest executable and registers it with CTest. Labels say which layer a test
# belongs to: unit (maths, config), component (one module on tiny models), scenario (estimator or
# loop runs), slow (long statistical runs). Tests run from the repository root so that they can
# name models and fixtures by their repository paths.
set(DVE_TEST_LABELS unit component scenario slow)
set(DVE_TEST_TMPDIR ${PROJECT_BINARY_DIR}/test_tmp/)
file(MAKE_DIRECTORY ${DVE_TEST_TMPDIR})

function(dve_test name)
  cmake_parse_arguments(T "" "" "LIBS;LABELS" ${ARGN})
  if(NOT T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "dve_test(${name}): no source files")
  endif()
  if(NOT T_LABELS)
    message(FATAL_ERROR "dve_test(${name}): give at least one of LABELS ${DVE_TEST_LABELS}")
  endif()
  foreach(label IN LISTS T_LABELS)
    if(NOT label IN_LIST DVE_TEST_LABELS)
      message(FATAL_ERROR "dve_test(${name}): unknown label '${label}' (known: ${DVE_TEST_LABELS})")
    endif()
  endforeach()
  add_executable(${name} ${T_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gmock GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  # Each build's tests write their files under the build folder (GoogleTest's TempDir()), so
  # two builds testing at once never share a folder.
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}"
                       ENVIRONMENT "TEST_TMPDIR=${DVE_TEST_TMPDIR}")
endfunction()
