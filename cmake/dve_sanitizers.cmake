# Checked builds for CI (.ci/run), each in its own build folder:
#   DVE_SANITIZE  AddressSanitizer + UndefinedBehaviorSanitizer on every target; the first report
#                 aborts the process (-fno-sanitize-recover=all, halt_on_error), so a test fails.
#   DVE_FUZZ      libFuzzer builds of the fuzz targets (dve_fuzz_target, cmake/dve_testing.cmake)
#                 and coverage feedback in every library they reach; needs clang.
option(DVE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DVE_FUZZ "Build the fuzz targets with libFuzzer (clang only)" OFF)
set(DVE_FUZZ_SECONDS 60 CACHE STRING "How long each fuzz test (label fuzz) fuzzes its target [s]")

if(DVE_SANITIZE)
  # Line tables only: reports name file and line at a fraction of full debug info's build time.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer
                      $<IF:$<CXX_COMPILER_ID:Clang>,-gline-tables-only,-g1>)
  add_link_options(-fsanitize=address,undefined)
  # What every process of the sanitized tests runs with (dve_test sets it on each test). Leak
  # reports from the uninstrumented EGL/Mesa stack are suppressed by library name only.
  # intercept_tls_get_addr=0: up to LLVM 16, the runtime's __tls_get_addr interceptor can take a
  # dynamic TLS block (of a dlopened library) for an old glibc header and read a wild range;
  # the leak checker's tracer then dies at exit ("Tracer caught signal 11"), now and then, with
  # no leak found. Seen once in CI, in `dve eval-features` (stop 31).
  set(DVE_SANITIZER_ENVIRONMENT
      "ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:detect_leaks=1:strict_string_checks=1:\
intercept_tls_get_addr=0"
      "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1"
      "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/tests/data/sanitizers/lsan.supp")
endif()

if(DVE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DVE_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
