# cmake -DSOURCE_DIR=<checkout> -DVERSION=<x.y.z> -DOUTPUT=<file.cpp> -P write_build_stamp.cmake
# Writes OUTPUT, a C++ source defining formbench_version(), formbench_git_commit() and
# formbench_code_digest(): the commit is `git rev-parse --short=12 HEAD` of SOURCE_DIR, with
# "-dirty" when a tracked file differs from it (what `git describe --dirty` calls dirty: untracked
# files do not count), or "unknown" outside a git checkout; the code digest is 16 hex digits of
# the SHA-256 of `git ls-tree -r HEAD` over the folders that build the binary (lib, apps, cmake,
# CMakeLists.txt) followed by BUILD_FLAGS (compiler, its version, build type and flags, from
# BuildStamp.cmake), the same for two commits that differ only in docs, tests, configs or results
# (so the run cache survives them) and different for another compiler or flags; empty outside git. OUTPUT is left untouched when its text would not change, so that the
# build recompiles nothing at an unchanged commit (BuildStamp.cmake runs this on every build).
foreach(var SOURCE_DIR VERSION OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "write_build_stamp.cmake needs -D${var}=...")
  endif()
endforeach()

set(commit unknown)
set(code_digest "")
find_program(FORMBENCH_GIT git)
if(FORMBENCH_GIT)
  execute_process(COMMAND ${FORMBENCH_GIT} rev-parse --show-toplevel --short=12 HEAD
                  WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE lines OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0)
    string(REPLACE "\n" ";" lines "${lines}")
    list(GET lines 0 toplevel)
    list(GET lines 1 head)
    file(REAL_PATH "${toplevel}" toplevel)
    file(REAL_PATH "${SOURCE_DIR}" source_dir)
    # A source tree unpacked inside some other repository is not that repository's commit.
    if(toplevel STREQUAL source_dir)
      # --no-optional-locks: a build must not take index.lock from a git command run meanwhile.
      execute_process(COMMAND ${FORMBENCH_GIT} --no-optional-locks status --porcelain --untracked-files=no
                      WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc
                      OUTPUT_VARIABLE changes ERROR_QUIET)
      if(rc EQUAL 0)
        set(commit ${head})
        if(NOT changes STREQUAL "")
          string(APPEND commit "-dirty")
        endif()
        execute_process(COMMAND ${FORMBENCH_GIT} ls-tree -r HEAD -- lib apps cmake CMakeLists.txt
                        WORKING_DIRECTORY ${SOURCE_DIR} RESULT_VARIABLE rc
                        OUTPUT_VARIABLE tree ERROR_QUIET)
        if(rc EQUAL 0)
          string(SHA256 code_digest "${tree}\nbuild flags: ${BUILD_FLAGS}")
          string(SUBSTRING "${code_digest}" 0 16 code_digest)
        endif()
      endif()
    endif()
  endif()
endif()

set(text "// Written by cmake/write_build_stamp.cmake on every build; edits are overwritten.
#include \"formbench/experiment/output_folder.hpp\"

namespace formbench {
std::string formbench_version() { return \"${VERSION}\"; }
std::string formbench_git_commit() { return \"${commit}\"; }
std::string formbench_code_digest() { return \"${code_digest}\"; }
}  // namespace formbench
")
set(old "")
if(EXISTS ${OUTPUT})
  file(READ ${OUTPUT} old)
endif()
if(NOT old STREQUAL text)
  # Written beside and renamed, so an interrupted build never leaves half a file.
  file(WRITE ${OUTPUT}.tmp "${text}")
  file(RENAME ${OUTPUT}.tmp ${OUTPUT})
  message(STATUS "formbench build stamp: ${VERSION} (${commit})")
endif()
