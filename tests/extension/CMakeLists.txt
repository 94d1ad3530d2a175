# The extension test: a true cost, a method kind and a basis function that exist only here, each
# one file with its registration line (src/), built as a library the way every folder of lib/ is
# (formbench_library: its src/*.cpp, linked whole), linked into a copy of the formbench command line
# and run end to end. Nothing references the three files: they are in the binary only because the
# library is linked whole (cmake/FormbenchLibrary.cmake). The same files as a plain static archive
# are dropped by the linker, which the second test shows, so the first one can fail.
formbench_library(extension DEPENDS formbench::methods formbench::costs)
target_compile_options(formbench_extension PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)  # test code
add_executable(formbench_extended ${CMAKE_SOURCE_DIR}/apps/formbench/main.cpp)
target_link_libraries(formbench_extended PRIVATE formbench_cli formbench::extension)
add_test(NAME extension_end_to_end
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/extension_test.sh
                 $<TARGET_FILE:formbench_extended> $<TARGET_FILE:formbench> ${CMAKE_SOURCE_DIR})

# The hazard the whole-archive link guards against: the same sources in a plain static archive,
# linked into the same command line, register nothing.
get_target_property(formbench_extension_sources formbench_extension SOURCES)
add_library(formbench_extension_plain STATIC ${formbench_extension_sources})
target_link_libraries(formbench_extension_plain PUBLIC formbench::methods formbench::costs)
target_compile_options(formbench_extension_plain PRIVATE $<$<CONFIG:Release,RelWithDebInfo>:-Og>)
add_executable(formbench_extended_plain ${CMAKE_SOURCE_DIR}/apps/formbench/main.cpp)
target_link_libraries(formbench_extended_plain PRIVATE formbench_cli formbench_extension_plain)
add_test(NAME extension_plain_archive_drops
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plain_archive_test.sh $<TARGET_FILE:formbench_extended_plain>)
set_tests_properties(extension_end_to_end extension_plain_archive_drops PROPERTIES LABELS extension)
