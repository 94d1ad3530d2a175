// formbench completion bash: the shell completion script, generated from this command line and
// the registries (completion_script.hpp).
#include <iostream>

#include "commands.hpp"
#include "completion_script.hpp"

namespace formbench::cli {

void register_completion_command(CLI::App& app, Action& action) {
  auto* completion = app.add_subcommand("completion", "print a shell completion script for formbench");
  completion->require_subcommand(1);
  auto* bash = completion->add_subcommand(
      "bash", "the bash completion (installed as share/bash-completion/completions/formbench); "
              "in a shell: source <(formbench completion bash)");
  bash->callback([&app, &action] {
    action = [&app] {
      std::cout << bash_completion_script(app);
      return kExitOk;
    };
  });
}

}  // namespace formbench::cli
