#include "shipped_data.hpp"

#include <system_error>
#include <vector>

#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"

namespace formbench::cli {
namespace fs = std::filesystem;

fs::path shipped_file(const std::string& relative, const std::string& what) {
  std::vector<fs::path> candidates;
  std::error_code ec;
  // An installed binary first: PREFIX/bin/formbench -> PREFIX/<datadir>/formbench/<relative>.
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) candidates.push_back(exe.parent_path().parent_path() / FORMBENCH_INSTALL_DATADIR / relative);
  candidates.push_back(fs::path(FORMBENCH_SOURCE_DIR) / relative);
  for (const fs::path& c : candidates)
    if (fs::is_regular_file(c, ec)) return c.lexically_normal();
  const std::string looked = join(candidates, ", ", [](const fs::path& c) { return c.lexically_normal().string(); });
  throw InputError({}, what, "no shipped " + relative + " found (looked at " + looked + "); give the file");
}

}  // namespace formbench::cli
