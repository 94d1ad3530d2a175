#pragma once
// The bash completion of formbench, generated from the command line itself (every command path of
// the CLI11 app, its subcommands, options and the kind of value each option takes, from its type
// name: option_values.hpp) and from the registries (true costs, method kinds, basis functions) and
// the enums it offers names of. `formbench completion bash` prints it; the build installs its
// output (cmake/Install.cmake), so the installed script cannot fall behind the binary.
#include <CLI/CLI.hpp>
#include <string>

namespace formbench::cli {

/// The whole script for `app` (the top-level formbench app with every subcommand added).
std::string bash_completion_script(const CLI::App& app);

}  // namespace formbench::cli
