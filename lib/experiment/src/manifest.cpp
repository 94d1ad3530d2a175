#include "formbench/experiment/manifest.hpp"

#include "formbench/core/json_fields.hpp"

namespace formbench {
namespace fs = std::filesystem;

int Manifest::steps() const {
  const auto experiment = config.find("experiment");
  if (experiment == config.end() || !experiment->is_object()) return 0;
  const auto steps = experiment->find("steps");
  return steps != experiment->end() && steps->is_number_integer() ? steps->get<int>() : 0;
}

namespace {
/// `p` absolute and normal, without a trailing separator ("/a/b/." -> "/a/b").
fs::path normal_absolute(const fs::path& p) {
  fs::path out = fs::absolute(p.empty() ? fs::path(".") : p).lexically_normal();
  if (!out.has_filename() && out.has_relative_path()) out = out.parent_path();
  return out;
}
}  // namespace

std::string relative_to_folder(const fs::path& path, const fs::path& folder) {
  if (path.empty()) return "";
  const fs::path to = normal_absolute(path);
  const fs::path relative = to.lexically_relative(normal_absolute(folder));
  return relative.empty() ? to.string() : relative.string();
}

nlohmann::json to_json(const Manifest& manifest) {
  Manifest copy = manifest;
  nlohmann::json out = nlohmann::json::object();
  FieldWriter writer(out);
  copy.serialize(writer);
  return out;
}

Manifest manifest_from_json(const nlohmann::json& stored, const std::string& file) {
  Manifest m;
  JsonFieldReader::read_into(stored, file, "", m);
  return m;
}

}  // namespace formbench
