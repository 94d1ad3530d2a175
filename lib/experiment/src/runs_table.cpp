#include "formbench/experiment/runs_table.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "formbench/core/printf_text.hpp"

namespace formbench {
namespace {
/// Full precision: runs.csv is the raw data, so a mean read back equals the record's bit for bit.
std::string exact_number(double v) { return printf_text("%.17g", v); }
}  // namespace

std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + '"';
}

std::string runs_to_csv(const std::vector<std::string>& true_costs, const std::vector<RunRecord>& runs,
                        const std::vector<std::optional<double>>& wall_s) {
  if (wall_s.size() != runs.size()) throw std::logic_error("runs_to_csv: one wall time per run expected");
  std::set<std::string> mean_names, counters;
  std::vector<std::map<std::string, double>> safety;
  for (const RunRecord& r : runs) {
    if (r.ok())
      for (const auto& [name, value] : r.means) mean_names.insert(name);
    safety.push_back(r.safety_counters());
    for (const auto& [name, value] : safety.back()) counters.insert(name);
  }
  std::vector<std::string> means;
  for (const std::string& c : true_costs)
    if (mean_names.count(c)) means.push_back(c);
  for (const std::string& name : mean_names)
    if (std::find(means.begin(), means.end(), name) == means.end()) means.push_back(name);

  std::ostringstream os;
  os << "id,environment,method,true_cost,trial,seed,status,reason";
  for (const std::string& name : means) os << ',' << csv_field("mean_" + name);
  for (const std::string& name : counters) os << ',' << csv_field("safety_" + name);
  os << ",wall_s\n";
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    os << csv_field(r.id) << ',' << csv_field(r.environment) << ',' << csv_field(r.method) << ','
       << csv_field(r.true_cost.run_word()) << ',' << r.trial << ',' << r.seed << ',' << to_string(r.status) << ','
       << csv_field(r.reason);
    for (const std::string& name : means) {
      os << ',';
      if (const std::optional<double> mean = r.mean(name)) os << exact_number(*mean);
    }
    for (const std::string& name : counters) {
      os << ',';
      if (auto it = safety[i].find(name); it != safety[i].end()) os << exact_number(it->second);
    }
    os << ',' << (wall_s[i] ? exact_number(*wall_s[i]) : std::string()) << '\n';
  }
  return os.str();
}

}  // namespace formbench
