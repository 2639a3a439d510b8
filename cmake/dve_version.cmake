# The git commit the build came from, for `dve --version` and run provenance. A build outside a
# git checkout reports "unknown" rather than failing.
find_package(Git QUIET)
set(DVE_GIT_HASH "unknown")
if(GIT_FOUND)
  execute_process(
    COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} describe --always --dirty --abbrev=12
    OUTPUT_VARIABLE git_hash OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_result)
  if(git_result EQUAL 0 AND git_hash)
    set(DVE_GIT_HASH "${git_hash}")
  endif()
endif()
