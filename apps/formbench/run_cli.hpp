#pragma once
// The command line's entry point and exit codes, without CLI11: what a main() needs (main.cpp,
// tests/extension), so that file compiles in a fraction of a second.

namespace formbench::cli {

/// Exit codes (docs/results.md): whose fault it is, so a script knows what to do next.
inline constexpr int kExitOk = 0;
inline constexpr int kExitCheckFailed = 1;   ///< compare drift, failed runs, a required claim fails
inline constexpr int kExitBadInput = 2;      ///< InputError: fix the input
inline constexpr int kExitInternal = 3;      ///< a bug in formbench
inline constexpr int kExitOutputError = 4;   ///< OutputError, ReadError: make room or fix the disk or path, rerun
inline constexpr int kExitFolderBusy = 5;    ///< FolderBusyError: another formbench writes there
inline constexpr int kExitInterrupted = 130; ///< SIGINT: rerun the same command to resume

/// The whole command line: parse `argv`, run the subcommand, return its exit code. A program
/// that links extra registry entries (a test's true cost or method) calls it from its main.
int run_cli(int argc, char** argv);

}  // namespace formbench::cli
