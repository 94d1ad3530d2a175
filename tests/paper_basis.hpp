#pragma once
// Basis specs with their default settings: one by name, and the paper's five (section 4.1), the
// basis set most tests of the bases and the planner build.
#include <string>
#include <vector>

#include "formbench/costs/basis_function.hpp"

inline formbench::BasisSpec basis_spec_named(const std::string& name) {
  formbench::BasisSpec spec;
  spec.name = name;
  return spec;
}

inline std::vector<formbench::BasisSpec> paper_basis_specs() {
  std::vector<formbench::BasisSpec> specs;
  for (const std::string& name : formbench::paper_basis_function_names())
    specs.push_back(basis_spec_named(name));
  return specs;
}
