#pragma once
// Each subcommand registers itself on the CLI11 app; the callbacks return the exit code.
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <string>
#include <utility>

#include "run_cli.hpp"

namespace formbench::cli {

/// Set by a subcommand's callback; run_cli returns it.
using Action = std::function<int()>;

/// The subcommand `name` of `parent`, whose flags live in one struct (`Flags`, returned with
/// it: its options fill the struct) and whose action, when it is the one parsed, is body(flags).
/// The app owns the struct through the callback, so every run_cli call starts from its defaults.
template <class Flags>
std::pair<CLI::App*, std::shared_ptr<Flags>> add_command_with_flags(CLI::App& parent, Action& action,
                                                                    int (*body)(const Flags&), const std::string& name,
                                                                    const std::string& description) {
  CLI::App* command = parent.add_subcommand(name, description);
  auto flags = std::make_shared<Flags>();
  command->callback([&action, flags, body] { action = [flags, body] { return body(*flags); }; });
  return {command, flags};
}

void register_env_commands(CLI::App& app, Action& action);
void register_trial_command(CLI::App& app, Action& action);
void register_run_commands(CLI::App& app, Action& action);
void register_bench_command(CLI::App& app, Action& action);
void register_claims_command(CLI::App& app, Action& action);
void register_report_command(CLI::App& app, Action& action);
/// `formbench completion bash`: the shell completion of `app`, which must be the top-level app.
void register_completion_command(CLI::App& app, Action& action);

/// Every subcommand above on the top-level `app`, as run_cli builds it.
void add_commands(CLI::App& app, Action& action);

}  // namespace formbench::cli
