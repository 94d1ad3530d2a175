#pragma once
// The paper's five basis functions (section 4.1), each with its default settings: the basis
// set most tests of the bases and the planner build.
#include <string>
#include <vector>

#include "formbench/costs/basis_function.hpp"

inline std::vector<formbench::BasisSpec> paper_basis_specs() {
  std::vector<formbench::BasisSpec> specs;
  for (const std::string& name : formbench::paper_basis_function_names()) {
    formbench::BasisSpec spec;
    spec.name = name;
    specs.push_back(spec);
  }
  return specs;
}
