#pragma once
// Each subcommand registers itself on the CLI11 app; the callbacks return the exit code.
#include <CLI/CLI.hpp>
#include <functional>

namespace formbench::cli {

/// Exit codes (docs/results.md): whose fault it is, so a script knows what to do next.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;   ///< compare drift, failed runs, a required claim fails
inline constexpr int kExitBadInput = 2;      ///< InputError: fix the input
inline constexpr int kExitInternal = 3;      ///< a bug in formbench
inline constexpr int kExitOutputError = 4;   ///< OutputError: make room or fix the path, rerun
inline constexpr int kExitFolderBusy = 5;    ///< FolderBusyError: another formbench writes there
inline constexpr int kExitInterrupted = 130; ///< SIGINT: rerun the same command to resume

/// The whole command line: parse `argv`, run the subcommand, return its exit code. A program
/// that links extra registry entries (a test's true cost or method) calls it from its main.
int run_cli(int argc, char** argv);

/// Set by a subcommand's callback; run_cli returns it.
using Action = std::function<int()>;
void register_env_commands(CLI::App& app, Action& action);
void register_trial_command(CLI::App& app, Action& action);
void register_run_commands(CLI::App& app, Action& action);
void register_bench_command(CLI::App& app, Action& action);
void register_claims_command(CLI::App& app, Action& action);

}  // namespace formbench::cli
