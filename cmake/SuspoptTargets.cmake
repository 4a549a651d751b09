# Strict warnings for the project's own targets only (dependencies come in as SYSTEM includes).
function(suspopt_strict_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
endfunction()

# Each library's sources in batches of 8 when SUSPOPT_UNITY_BUILD is on (see CMakeLists.txt).
function(suspopt_unity_build target)
  if(SUSPOPT_UNITY_BUILD)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 8)
  endif()
endfunction()

# A static library of the project, suspopt::<export_name>, built from the current folder's sources
# with strict warnings; its public headers install to include/suspopt/<folder>, the folder's path
# in the source tree (core/kinematics, solvers, ...). Headers under the folder's internal/ are the
# implementation's own: they are not installed, and no public header includes one.
function(suspopt_library target export_name)
  add_library(${target} STATIC ${ARGN})
  add_library(suspopt::${export_name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name} POSITION_INDEPENDENT_CODE ON)
  suspopt_strict_warnings(${target})
  suspopt_unity_build(${target})
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  install(DIRECTORY ./ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/suspopt/${folder}
          FILES_MATCHING PATTERN "*.h" PATTERN "data" EXCLUDE PATTERN "internal" EXCLUDE)
endfunction()
