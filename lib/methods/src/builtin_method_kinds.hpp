#pragma once
// The registry entries of the built-in kinds, each defined beside its method.
#include "formbench/methods/method_registry.hpp"

namespace formbench {
MethodKind fp_aw_method_kind();  // planning_method.cpp
MethodKind fp_method_kind();     // planning_method.cpp
MethodKind fs_method_kind();     // shape_method.cpp
MethodKind af_method_kind();     // shape_method.cpp
}  // namespace formbench
