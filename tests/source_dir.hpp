#pragma once
// The repository's root as the test executables see it (FORMBENCH_SOURCE_DIR, defined for every
// test by tests/CMakeLists.txt): one definition, so test files can share a unity build.
#include <filesystem>

inline const std::filesystem::path kSource = FORMBENCH_SOURCE_DIR;
