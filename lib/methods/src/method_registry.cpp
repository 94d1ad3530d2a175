#include "formbench/methods/method_registry.hpp"

#include <stdexcept>

#include "builtin_method_kinds.hpp"

namespace formbench {
namespace {
std::vector<MethodKind>& registry() {
  static std::vector<MethodKind> entries{fp_aw_method_kind(), fp_method_kind(), fs_method_kind(),
                                         af_method_kind()};
  return entries;
}
}  // namespace

const std::vector<MethodKind>& method_registry() { return registry(); }

bool register_method_kind(MethodKind kind) {
  if (kind.kind.empty()) throw std::invalid_argument("a method kind needs a name");
  if (!kind.parse || !kind.make || !kind.write)
    throw std::invalid_argument("method kind '" + kind.kind + "' needs parse, make and write functions");
  if (find_method_kind(kind.kind))
    throw std::invalid_argument("method kind '" + kind.kind + "' is registered twice");
  registry().push_back(std::move(kind));
  return true;
}

const MethodKind* find_method_kind(const std::string& kind) {
  for (const MethodKind& k : registry())
    if (k.kind == kind) return &k;
  return nullptr;
}

std::vector<std::string> method_kind_names() {
  std::vector<std::string> names;
  for (const MethodKind& k : registry()) names.push_back(k.kind);
  return names;
}

}  // namespace formbench

#include "formbench/methods/method_config.hpp"

namespace formbench {
std::unique_ptr<FormationMethod> make_method(const MethodConfig& config, const MethodContext& context) {
  if (!config.parameters) throw std::invalid_argument("method '" + config.name + "' has no parameters");
  const MethodKind* kind = find_method_kind(config.kind);
  if (!kind) throw std::invalid_argument("unknown method kind '" + config.kind + "'");
  return kind->make(*config.parameters, context);
}
}  // namespace formbench
