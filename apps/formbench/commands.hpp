#pragma once
// Each subcommand registers itself on the CLI11 app; the callbacks return the exit code.
#include <CLI/CLI.hpp>
#include <functional>

#include "run_cli.hpp"

namespace formbench::cli {

/// Set by a subcommand's callback; run_cli returns it.
using Action = std::function<int()>;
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
