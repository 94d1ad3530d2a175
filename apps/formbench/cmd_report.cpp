// formbench report DIR [--out FILE] [--baseline B]: the HTML page of a result folder (report.hpp).
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "option_values.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/experiment/folder_lock.hpp"
#include "formbench/report/report.hpp"
#include "shipped_data.hpp"

namespace formbench::cli {

namespace {

struct ReportFlags {
  std::string folder, out, baseline, claims_file;
  double tolerance = 0.05;
};

int report_command(const ReportFlags& f) {
  namespace fs = std::filesystem;
  ReportOptions options;
  options.folder = f.folder;
  options.claims_file = f.claims_file.empty() ? shipped_file("configs/claims/paper.yaml", "--claims") : fs::path(f.claims_file);
  if (!f.baseline.empty()) options.baseline = f.baseline;
  options.tolerance = f.tolerance;
  const fs::path page = f.out.empty() ? fs::path(f.folder) / "report.html" : fs::path(f.out);
  std::error_code ec;
  if (!fs::is_directory(f.folder, ec))
    throw InputError({f.folder}, "DIR", fs::exists(f.folder, ec) ? "is not a folder" : "no such folder");
  if (!f.out.empty() && !fs::is_directory(fs::absolute(page).parent_path(), ec))
    throw InputError({f.out}, "--out", "the folder of the page does not exist");
  // Written into the folder: one writer at a time, and no run changing it while it is read
  // (folder_lock.hpp). Everything is read before the page is written, whole (atomic_file.hpp).
  std::optional<FolderLock> lock;
  if (fs::equivalent(fs::absolute(page).parent_path(), f.folder, ec)) lock.emplace(f.folder, FolderLockOptions{"formbench report"});
  const std::string html = report_to_html(read_report_input(options));
  write_file_atomically(page, html);
  std::cout << "wrote " << page.string() << " (" << html.size() / 1024 << " KiB)\n";
  return kExitOk;
}

}  // namespace

void register_report_command(CLI::App& app, Action& action) {
  auto [report, f] = add_command_with_flags(app, action, &report_command, "report",
                                 "write one self-contained HTML page of a result folder: claims, tables beside "
                                 "the paper's, spread, figures, provenance");
  report->add_option("folder", f->folder, "result folder (complete: every run has its record)")->required()->type_name(value::kFolder);
  report->add_option("--out", f->out, "the page to write (default: FOLDER/report.html)")->type_name(value::kFile);
  report->add_option("--baseline", f->baseline, "mark every cell that moved against this folder or tables.csv, as compare does")->type_name(value::kPath);
  report->add_option("--tolerance", f->tolerance, "compare's tolerance for --baseline: |cur - base| <= tol * max(1, |base|)")
      ->capture_default_str();
  report->add_option("--claims", f->claims_file, "claims YAML (default: the shipped configs/claims/paper.yaml)")->type_name(value::kYaml);
}

}  // namespace formbench::cli
