# The version and git commit that `formbench --version`, every manifest.json and the bench header
# report. The commit is read on every build, not when CMake configures: a configure-time value goes
# stale after the next commit and would stamp new results with old code. The target
# formbench_build_stamp always runs write_build_stamp.cmake, which rewrites the generated source
# only when its text changes, so a build at an unchanged commit recompiles nothing.
set(FORMBENCH_BUILD_STAMP_SOURCE ${PROJECT_BINARY_DIR}/generated/build_stamp.cpp)
# What besides the committed sources decides the numbers a binary computes: the compiler and the
# flags of the build type (per-target flags live in the CMake files, which the digest covers).
string(TOUPPER "${CMAKE_BUILD_TYPE}" _formbench_build_type)
set(FORMBENCH_BUILD_FLAGS "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} | ${CMAKE_BUILD_TYPE} | ${CMAKE_CXX_FLAGS} | ${CMAKE_CXX_FLAGS_${_formbench_build_type}}")
add_custom_target(formbench_build_stamp
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION}
          -DOUTPUT=${FORMBENCH_BUILD_STAMP_SOURCE} "-DBUILD_FLAGS=${FORMBENCH_BUILD_FLAGS}"
          -P ${CMAKE_CURRENT_LIST_DIR}/write_build_stamp.cmake
  BYPRODUCTS ${FORMBENCH_BUILD_STAMP_SOURCE}
  VERBATIM)

# Compile the stamp into `target` (it defines formbench_version() and formbench_git_commit()).
function(formbench_add_build_stamp target)
  target_sources(${target} PRIVATE ${FORMBENCH_BUILD_STAMP_SOURCE})
  add_dependencies(${target} formbench_build_stamp)
endfunction()
