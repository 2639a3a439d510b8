# Usage: cmake -DSOURCE_DIR=<repo> -DOUTPUT=<header> -DVERSION=<x.y.z> -P write_build_info.cmake
# Writes the build-info header with the current git commit, touching it only when the content
# changes, so `dve --version` names the commit that was built without forcing rebuilds.
set(git_hash "unknown")
find_package(Git QUIET)
if(GIT_FOUND)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
    OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE result)
  if(result EQUAL 0 AND described)
    set(git_hash "${described}")
  endif()
endif()
set(content "#pragma once\n\n// Generated at build time by cmake/write_build_info.cmake.\n"
            "#define DVE_VERSION \"${VERSION}\"\n#define DVE_GIT_HASH \"${git_hash}\"\n")
string(CONCAT content ${content})
if(EXISTS "${OUTPUT}")
  file(READ "${OUTPUT}" existing)
endif()
if(NOT "${existing}" STREQUAL "${content}")
  file(WRITE "${OUTPUT}" "${content}")
endif()
