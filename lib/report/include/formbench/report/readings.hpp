#pragma once
// The readings a result folder ran under, from its manifest's resolved `config`: for each method,
// the choices docs/fidelity.md classifies (neighbour sets and zeta of each basis function, the
// weight fit, Algorithm 1's validation point, the weight floor, FP's static weights, Adam's
// stopping rule, the box of FS and AF, the certificate), and every scalar setting of the
// experiment (true costs, trials, steps, seed, true-cost parameters, leader, perturbation).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace formbench {

struct ReadingRow {
  std::string name;                 ///< "f protection: neighbours, zeta", "weight fit", ...
  std::vector<std::string> values;  ///< one per method; "" where the method has no such key
};

struct Readings {
  std::vector<std::string> methods;  ///< in the manifest's order
  std::vector<ReadingRow> rows;      ///< only rows some method has
  std::vector<std::pair<std::string, std::string>> experiment;  ///< "trials" -> "5", "leader.gain" -> "1.0"
};

/// Readings of a manifest's `config` (config.methods[].config, config.experiment). A key a method
/// lacks is left blank; throws InputError naming `manifest_file` when `config` is not an object
/// with a `methods` list.
Readings readings_of(const nlohmann::json& config, const std::string& manifest_file);

}  // namespace formbench
