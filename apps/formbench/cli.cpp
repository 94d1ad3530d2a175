// The formbench command line: every subcommand on one CLI11 app, errors turned into exit codes.
#include <iostream>

#include "commands.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/output_error.hpp"
#include "formbench/core/read_error.hpp"
#include "formbench/experiment/folder_lock.hpp"
#include "formbench/experiment/output_folder.hpp"  // formbench_version(), formbench_git_commit()


namespace formbench::cli {

void add_commands(CLI::App& app, Action& action) {
  register_env_commands(app, action);
  register_trial_command(app, action);
  register_run_commands(app, action);
  register_claims_command(app, action);
  register_report_command(app, action);
  register_bench_command(app, action);
  register_completion_command(app, action);
}

int run_cli(int argc, char** argv) {
  CLI::App app{"formbench: batch experiments for multi-robot formation planning"};
  app.set_version_flag("--version", formbench::formbench_version() + " (" + formbench::formbench_git_commit() + ")");
  app.require_subcommand(1);
  Action action;
  add_commands(app, action);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help, --version
    // One line like every other input error (CLI11's own output is two lines, unprefixed).
    std::cerr << "formbench: error: " << e.what() << " (see formbench --help)\n";
    return kExitBadInput;
  }
  // Whose fault an error is decides the exit code (run_cli.hpp); the message is one line.
  auto report = [](const char* what, const std::exception& e, int code) {
    std::cerr << "formbench: " << what << e.what() << "\n";
    return code;
  };
  try {
    return action ? action() : kExitOk;
  } catch (const formbench::InputError& e) {
    return report("error: ", e, kExitBadInput);
  } catch (const formbench::OutputError& e) {
    return report("error: cannot write output: ", e, kExitOutputError);
  } catch (const formbench::ReadError& e) {
    return report("error: cannot read: ", e, kExitOutputError);
  } catch (const formbench::FolderBusyError& e) {
    return report("error: ", e, kExitFolderBusy);
  } catch (const std::exception& e) {
    return report("internal error: ", e, kExitInternal);
  }
}

}  // namespace formbench::cli
