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

namespace {

struct ClaimsFlags {
  std::string folder, claims_file, junit_file;
};

int claims_command(const ClaimsFlags& f) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(f.folder, ec))
    throw InputError({f.folder}, "RESULT_DIR", fs::exists(f.folder, ec) ? "is not a folder" : "no such folder");
  const fs::path file = f.claims_file.empty() ? shipped_file("configs/claims/paper.yaml", "CLAIMS_FILE")
                                              : fs::path(f.claims_file);
  // claims.json is written into the folder: one writer at a time (folder_lock.hpp).
  FolderLock lock(f.folder, FolderLockOptions{"formbench claims"});
  const ClaimsReport report = check_claims_on_folder(f.folder, file);
  write_file_atomically(fs::path(f.folder) / "claims.json", claims_to_json(report));
  if (!f.junit_file.empty()) write_file_atomically(f.junit_file, junit_to_xml(claims_to_junit(report)));
  std::cout << claims_to_text(report);
  std::cout << "wrote " << (fs::path(f.folder) / "claims.json").string() << "\n";
  if (!f.junit_file.empty()) std::cout << "wrote " << f.junit_file << "\n";
  return report.required_hold ? kExitOk : kExitCheckFailed;
}

}  // namespace

void register_claims_command(CLI::App& app, Action& action) {
  auto [claims, f] = add_command_with_flags(
      app, action, &claims_command, "claims",
      "check a claims file on a result folder, write claims.json; exit 1 when a required claim fails");
  claims->add_option("folder", f->folder, "result folder (complete: every run has its record)")->required()->type_name(value::kFolder);
  claims->add_option("claims", f->claims_file, "claims YAML (default: the shipped configs/claims/paper.yaml)")->type_name(value::kYaml);
  claims->add_option("--junit", f->junit_file, "also write a JUnit XML report, one test case per claim (docs/ci.md)")->type_name(value::kFile);
}

}  // namespace formbench::cli
