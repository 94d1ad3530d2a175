// formbench claims RESULT_DIR [CLAIMS_FILE]: check a claims file on a result folder (claims.hpp).
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "option_values.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/folder_lock.hpp"
#include "formbench/experiment/junit_reports.hpp"
#include "formbench/experiment/output_folder.hpp"
#include "shipped_data.hpp"

namespace formbench::cli {

void register_claims_command(CLI::App& app, Action& action) {
  auto* claims = app.add_subcommand(
      "claims", "check a claims file on a result folder, write claims.json; exit 1 when a required claim fails");
  static std::string folder, claims_file, junit_file;
  claims->add_option("folder", folder, "result folder (complete: every run has its record)")->required()->type_name(value::kFolder);
  claims->add_option("claims", claims_file, "claims YAML (default: the shipped configs/claims/paper.yaml)")->type_name(value::kYaml);
  claims->add_option("--junit", junit_file, "also write a JUnit XML report, one test case per claim (docs/ci.md)")
      ->type_name(value::kFile);
  claims->callback([&action] {
    action = [] {
      namespace fs = std::filesystem;
      std::error_code ec;
      if (!fs::is_directory(folder, ec))
        throw InputError({folder}, "RESULT_DIR", fs::exists(folder, ec) ? "is not a folder" : "no such folder");
      const fs::path file = claims_file.empty() ? shipped_file("configs/claims/paper.yaml", "CLAIMS_FILE")
                                                : fs::path(claims_file);
      // claims.json is written into the folder: one writer at a time (folder_lock.hpp).
      FolderLock lock(folder, FolderLockOptions{"formbench claims"});
      const ClaimsReport report = check_claims_on_folder(folder, file);
      write_file_atomically(fs::path(folder) / "claims.json", claims_to_json(report));
      if (!junit_file.empty()) write_file_atomically(junit_file, junit_to_xml(claims_to_junit(report)));
      std::cout << claims_to_text(report);
      std::cout << "wrote " << (fs::path(folder) / "claims.json").string() << "\n";
      if (!junit_file.empty()) std::cout << "wrote " << junit_file << "\n";
      return report.required_hold ? kExitOk : kExitCheckFailed;
    };
  });
}

}  // namespace formbench::cli
