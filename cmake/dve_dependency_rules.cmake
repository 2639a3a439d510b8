# The estimator is the system under test and must build with Eigen and OpenCV alone, so that it
# runs unchanged on recorded data. Two checks enforce it:
#  - every source file under estimator/ is scanned for MuJoCo, EGL/OpenGL and yaml-cpp includes
#    (cmake/check_estimator_sources.cmake, also run by CTest on a known-bad fixture);
#  - every target defined under estimator/ is checked for links to those libraries.

set(DVE_FORBIDDEN_ESTIMATOR_LINKS mujoco::mujoco mujoco yaml-cpp yaml-cpp::yaml-cpp
    OpenGL::EGL OpenGL::OpenGL OpenGL::GL EGL GL)

function(_dve_collect_targets dir out_var)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    _dve_collect_targets(${sub} sub_targets)
    list(APPEND targets ${sub_targets})
  endforeach()
  set(${out_var} ${targets} PARENT_SCOPE)
endfunction()

function(_dve_check_links target chain)
  foreach(property LINK_LIBRARIES INTERFACE_LINK_LIBRARIES)
    get_target_property(libs ${target} ${property})
    if(NOT libs)
      continue()
    endif()
    foreach(lib IN LISTS libs)
      if(lib IN_LIST DVE_FORBIDDEN_ESTIMATOR_LINKS)
        message(FATAL_ERROR
          "estimator target '${chain}' links '${lib}': the estimator must not depend on "
          "MuJoCo, EGL/OpenGL or yaml-cpp (see README, Folder map)")
      endif()
      if(TARGET ${lib})
        get_target_property(imported ${lib} IMPORTED)
        if(NOT imported)
          _dve_check_links(${lib} "${chain} -> ${lib}")
        endif()
      endif()
    endforeach()
  endforeach()
endfunction()

function(dve_check_estimator_dependencies)
  execute_process(
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}/estimator
            -P ${PROJECT_SOURCE_DIR}/cmake/check_estimator_sources.cmake
    RESULT_VARIABLE scan_result)
  if(NOT scan_result EQUAL 0)
    message(FATAL_ERROR "estimator/ includes a forbidden header (see the message above)")
  endif()
  if(EXISTS ${PROJECT_SOURCE_DIR}/estimator/CMakeLists.txt)
    _dve_collect_targets(${PROJECT_SOURCE_DIR}/estimator estimator_targets)
  endif()
  foreach(target IN LISTS estimator_targets)
    _dve_check_links(${target} ${target})
  endforeach()
endfunction()
