# formbench_library(name SOURCES a.cpp ... [DEPENDS target ...] [PRIVATE_DEPENDS target ...])
# One library of lib/: target formbench_<name>, alias formbench::<name>, its headers under
# <folder>/include (public), its dependencies public unless PRIVATE_DEPENDS (docs/architecture.md).
function(formbench_library name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  add_library(formbench_${name} ${L_SOURCES})
  add_library(formbench::${name} ALIAS formbench_${name})
  target_include_directories(formbench_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(formbench_${name} PUBLIC ${L_DEPENDS} PRIVATE ${L_PRIVATE_DEPENDS})
endfunction()
