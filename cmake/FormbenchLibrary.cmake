# formbench_library(name [SOURCES a.cpp ...] [DEPENDS target ...] [PRIVATE_DEPENDS target ...])
# One library of lib/: target formbench_<name>, alias formbench::<name>, its headers under
# <folder>/include (public), its dependencies public unless PRIVATE_DEPENDS (docs/architecture.md).
# Its sources: every src/*.cpp of the folder, so a new file (a true cost, a method kind, a basis
# function) needs no line here; SOURCES lists them instead where one folder holds two libraries
# (lib/solvers) or files of another target (lib/core's allocation hooks). Re-globbed at build
# time (CONFIGURE_DEPENDS): a file added or removed reconfigures.
#
# formbench::<name> links the archive whole (WHOLE_ARCHIVE), wherever it is linked: a file that
# only registers an entry from a static initialiser is referenced by no other object, and the
# linker would leave it out of a plain static archive's link (tests/extension/CMakeLists.txt shows both).
function(formbench_library name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPENDS;PRIVATE_DEPENDS" ${ARGN})
  if(L_SOURCES)
    set(sources ${L_SOURCES})
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  endif()
  add_library(formbench_${name} STATIC ${sources})
  target_include_directories(formbench_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(formbench_${name} PUBLIC ${L_DEPENDS} PRIVATE ${L_PRIVATE_DEPENDS})
  # What everything else links: the archive, whole. Only through this target, since CMake refuses
  # a library linked both with and without a feature.
  add_library(formbench_${name}_whole INTERFACE)
  target_link_libraries(formbench_${name}_whole INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,formbench_${name}>")
  add_library(formbench::${name} ALIAS formbench_${name}_whole)
endfunction()
