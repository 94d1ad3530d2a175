#include "formbench/methods/method_registry.hpp"

#include <stdexcept>

#include "builtin_method_kinds.hpp"
#include "formbench/core/registry.hpp"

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
  if (!kind.parse || !kind.make || !kind.write)
    throw std::invalid_argument("method kind '" + kind.kind + "' needs parse, make and write functions");
  add_entry(registry(), &MethodKind::kind, std::move(kind), "method kind");
  return true;
}

const MethodKind* find_method_kind(const std::string& kind) { return find_entry(registry(), &MethodKind::kind, kind); }

std::vector<std::string> method_kind_names() { return entry_names(registry(), &MethodKind::kind); }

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
