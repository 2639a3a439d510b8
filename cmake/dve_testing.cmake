# dve_test(<name> <source>... LIBS <lib>... LABELS <label>...)
#
# Declares one GoogleTest executable and registers it with CTest. Labels say which layer a test
# belongs to: unit (maths, config), component (one module on tiny models), scenario (estimator or
# loop runs), slow (long statistical runs). Fuzz runs (dve_fuzz_target below) have the label
# fuzz. Tests run from the repository root so that they can name models and fixtures by their
# repository paths.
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
  set(environment "TEST_TMPDIR=${DVE_TEST_TMPDIR}" ${DVE_SANITIZER_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "${environment}")
  foreach(label IN LISTS T_LABELS)
    set_property(GLOBAL APPEND PROPERTY DVE_TEST_TARGETS_${label} ${name})
  endforeach()
endfunction()

# dve_checked_tests_target(): the target `checked_tests` builds what the sanitizer stage of CI
# runs (the unit, component and fuzz tests, and `dve`, which component tests call), and not the
# scenario tests it leaves to the normal build. Call it after every test is declared.
function(dve_checked_tests_target)
  get_property(unit GLOBAL PROPERTY DVE_TEST_TARGETS_unit)
  get_property(component GLOBAL PROPERTY DVE_TEST_TARGETS_component)
  get_property(fuzz GLOBAL PROPERTY DVE_FUZZ_TARGETS)
  add_custom_target(checked_tests)
  add_dependencies(checked_tests dve ${unit} ${component} ${fuzz})
endfunction()

# dve_fuzz_target(<name> <source>... LIBS <lib>... SEEDS <file>...)
#
# A fuzz target: <source> defines LLVMFuzzerTestOneInput. In every build it is an executable that
# runs the files it is given once each (tests/test_utilities/fuzz_replay_main.cc), and the test
# <name>_regressions (label unit) runs it on the SEEDS and on tests/data/fuzz/<name>/, the inputs
# that once crashed it. With DVE_FUZZ it is linked with libFuzzer instead, and the test <name>
# (label fuzz) fuzzes it for DVE_FUZZ_SECONDS from the SEEDS (tools/run-fuzzer).
function(dve_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS;SEEDS" ${ARGN})
  if(NOT F_UNPARSED_ARGUMENTS OR NOT F_SEEDS)
    message(FATAL_ERROR "dve_fuzz_target(${name}): give its sources and SEEDS")
  endif()
  if(DVE_FUZZ)
    add_executable(${name} ${F_UNPARSED_ARGUMENTS})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${name} ${F_UNPARSED_ARGUMENTS}
                   ${PROJECT_SOURCE_DIR}/tests/test_utilities/fuzz_replay_main.cc)
  endif()
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY DVE_FUZZ_TARGETS ${name})

  list(TRANSFORM F_SEEDS PREPEND ${PROJECT_SOURCE_DIR}/)
  file(GLOB regressions CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/tests/data/fuzz/${name}/*)
  add_test(NAME ${name}_regressions COMMAND ${name} ${regressions} ${F_SEEDS}
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(${name}_regressions PROPERTIES LABELS unit)
  if(DVE_FUZZ)
    add_test(NAME ${name}
             COMMAND ${PROJECT_SOURCE_DIR}/tools/run-fuzzer $<TARGET_FILE:${name}>
                     ${DVE_FUZZ_SECONDS} ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzzing ${F_SEEDS}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    math(EXPR timeout_s "${DVE_FUZZ_SECONDS} + 120")
    set_tests_properties(${name} PROPERTIES LABELS fuzz TIMEOUT ${timeout_s})
  endif()
  if(DVE_SANITIZER_ENVIRONMENT)
    set_tests_properties(${name}_regressions PROPERTIES ENVIRONMENT "${DVE_SANITIZER_ENVIRONMENT}")
  endif()
endfunction()
