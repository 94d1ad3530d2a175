#include "formbench/experiment/claims.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "formbench/core/yaml_reader.hpp"
#include "formbench/experiment/bootstrap.hpp"

namespace formbench {
namespace {

const std::vector<std::string> kHoldsIfNames = {"at_least", "above", "at_most", "below"};

nlohmann::json number_json(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string fixed(double v, int digits = 2) {
  if (!std::isfinite(v)) return "n/a";
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

const char* symbol(HoldsIf h) {
  switch (h) {
    case HoldsIf::kAtLeast: return ">=";
    case HoldsIf::kAbove: return ">";
    case HoldsIf::kAtMost: return "<=";
    case HoldsIf::kBelow: return "<";
  }
  return "?";
}

}  // namespace

const char* to_string(HoldsIf h) { return kHoldsIfNames[static_cast<std::size_t>(h)].c_str(); }

bool holds(HoldsIf h, double value, double threshold) {
  switch (h) {
    case HoldsIf::kAtLeast: return value >= threshold;
    case HoldsIf::kAbove: return value > threshold;
    case HoldsIf::kAtMost: return value <= threshold;
    case HoldsIf::kBelow: return value < threshold;
  }
  return false;
}

ClaimsFile load_claims_file(const std::filesystem::path& file, const Tables& tables) {
  YamlReader r(load_yaml_file(file), file.string());
  ClaimsFile out;
  out.file = file.string();
  YamlReader b = r.child("bootstrap", true);
  out.bootstrap.resamples = static_cast<int>(b.integer("resamples", 1, 1'000'000, 2000));
  out.bootstrap.seed = static_cast<std::uint64_t>(b.integer("seed", 0, 1LL << 62, 1));
  out.bootstrap.level = b.number_in("level", 0, 1, 0.95);
  if (out.bootstrap.level <= 0 || out.bootstrap.level >= 1) b.fail("level", "must lie strictly between 0 and 1");
  b.finish();
  std::vector<YamlReader> claims = r.children("claims");
  if (claims.empty()) r.fail("claims", "needs at least one claim");
  std::set<std::string> ids;
  for (YamlReader& c : claims) {
    Claim claim;
    claim.id = c.string("id");
    if (claim.id.empty()) c.fail("id", "must not be empty");
    if (!ids.insert(claim.id).second) c.fail("id", "claim id '" + claim.id + "' is given twice");
    claim.text = c.string("text");
    claim.kind = find_claim_kind(c.choice("kind", claim_kind_names()));
    YamlReader parameters = c.child("parameters");
    claim.parameters = claim.kind->read(parameters, tables);
    parameters.finish();
    claim.threshold = c.number("threshold");
    const std::string h = c.choice("holds_if", kHoldsIfNames);
    claim.holds_if = static_cast<HoldsIf>(std::find(kHoldsIfNames.begin(), kHoldsIfNames.end(), h) - kHoldsIfNames.begin());
    claim.required = c.boolean("required");
    c.finish();
    out.claims.push_back(std::move(claim));
  }
  r.finish();
  return out;
}

ClaimsReport check_claims(const ClaimsFile& file, const Tables& tables, const std::vector<CellTrials>& trials) {
  ClaimsReport report;
  report.claims_file = file.file;
  report.bootstrap = file.bootstrap;
  std::vector<std::vector<double>> samples(file.claims.size());
  for (int k = 0; k < file.bootstrap.resamples; ++k) {
    const Tables resampled = bootstrap_resample(tables, trials, file.bootstrap.seed, k);
    for (std::size_t i = 0; i < file.claims.size(); ++i)
      samples[i].push_back(file.claims[i].kind->value(resampled, file.claims[i].parameters));
  }
  for (std::size_t i = 0; i < file.claims.size(); ++i) {
    const Claim& c = file.claims[i];
    ClaimResult r;
    r.claim = c;
    r.value = c.kind->value(tables, c.parameters);
    r.holds = holds(c.holds_if, r.value, c.threshold);
    const PercentileInterval interval = percentile_interval(samples[i], file.bootstrap.level);
    r.low = interval.low;
    r.high = interval.high;
    r.undefined_resamples = interval.undefined;
    // Monotone verdicts: the interval is on one side of the threshold iff both ends agree.
    r.confident = std::isfinite(r.low) && holds(c.holds_if, r.low, c.threshold) == r.holds &&
                  holds(c.holds_if, r.high, c.threshold) == r.holds;
    r.rank = c.kind->rank_opinion(tables, c.parameters);
    for (const auto* names : {&c.parameters.methods, &c.parameters.others})
      for (const std::string& m : *names) r.totals[m] = relative_total(tables, m, c.parameters);
    if (c.required && !r.holds) report.required_hold = false;
    report.results.push_back(std::move(r));
  }
  return report;
}

std::string claims_to_json(const ClaimsReport& report) {
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    nlohmann::json totals = nlohmann::json::object();
    for (const auto& [m, v] : r.totals) totals[m] = number_json(v);
    nlohmann::json ranks = nlohmann::json::object();
    for (const auto& [m, v] : r.rank.mean_ranks) ranks[m] = number_json(v);
    claims.push_back({{"id", c.id},
                      {"text", c.text},
                      {"kind", c.kind->name()},
                      {"parameters", c.kind->to_json(c.parameters)},
                      {"threshold", c.threshold},
                      {"holds_if", to_string(c.holds_if)},
                      {"required", c.required},
                      {"value", number_json(r.value)},
                      {"verdict", r.holds ? "holds" : "fails"},
                      {"interval", {{"low", number_json(r.low)}, {"high", number_json(r.high)},
                                    {"undefined_resamples", r.undefined_resamples}}},
                      {"confident", r.confident},
                      {"totals", totals},
                      {"rank_opinion", {{"verdict", r.rank.holds ? "holds" : "fails"},
                                        {"rule", r.rank.rule},
                                        {"mean_ranks", ranks}}}});
  }
  nlohmann::json j = {
      {"schema", "formbench.claims/1"},
      {"folder", report.folder},
      {"claims_file", report.claims_file},
      {"config_digest", report.config_digest},
      {"bootstrap", {{"resamples", report.bootstrap.resamples},
                     {"seed", report.bootstrap.seed},
                     {"level", report.bootstrap.level},
                     {"method", "percentile; trials resampled with replacement within each (true cost, "
                                "environment, method) cell"}}},
      {"required_hold", report.required_hold},
      {"claims", claims}};
  return j.dump(2) + "\n";
}

std::string claims_to_text(const ClaimsReport& report) {
  std::ostringstream os;
  const int percent = static_cast<int>(std::lround(100 * report.bootstrap.level));
  os << "claims of " << report.claims_file << " on " << report.folder << "\n"
     << "bootstrap: " << report.bootstrap.resamples << " resamples of the trials within each cell, seed "
     << report.bootstrap.seed << ", " << percent << "% percentile interval\n\n";
  std::size_t id_width = 5;
  for (const ClaimResult& r : report.results) id_width = std::max(id_width, r.claim.id.size());
  os << std::left << std::setw(static_cast<int>(id_width) + 2) << "claim" << std::setw(9) << "verdict"
     << std::setw(9) << "value" << std::setw(11) << "holds if" << std::setw(20)
     << (std::to_string(percent) + "% interval") << std::setw(11) << "confident" << std::setw(11) << "mean rank"
     << "required\n";
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    os << std::setw(static_cast<int>(id_width) + 2) << c.id << std::setw(9) << (r.holds ? "holds" : "fails")
       << std::setw(9) << fixed(r.value) << std::setw(11)
       << (std::string(symbol(c.holds_if)) + " " + fixed(c.threshold)) << std::setw(20)
       << ("[" + fixed(r.low) + ", " + fixed(r.high) + "]") << std::setw(11) << (r.confident ? "yes" : "no")
       << std::setw(11) << (r.rank.holds ? "holds" : "fails") << (c.required ? "yes" : "no") << "\n";
  }
  os << std::right;
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    os << "\n(" << c.id << ") " << c.text << "\n    " << c.kind->name() << " on "
       << (c.parameters.true_cost == "ALL" ? std::string("every true cost") : c.parameters.true_cost)
       << ", relative-cost totals T:";
    for (const std::string& m : c.parameters.methods) os << " " << m << " " << fixed(r.totals.at(m));
    os << " |";
    for (const std::string& m : c.parameters.others) os << " " << m << " " << fixed(r.totals.at(m));
    os << "\n    value " << fixed(r.value, 3) << (r.holds ? " holds" : " fails") << " (" << symbol(c.holds_if)
       << " " << fixed(c.threshold, 3) << ")";
    if (r.undefined_resamples) os << "; " << r.undefined_resamples << " resample(s) undefined";
    os << "\n    mean rank: " << r.rank.rule << "\n";
  }
  int required = 0, required_holding = 0;
  for (const ClaimResult& r : report.results)
    if (r.claim.required) {
      ++required;
      required_holding += r.holds ? 1 : 0;
    }
  os << "\nrequired claims holding: " << required_holding << " of " << required << "\n";
  return os.str();
}

}  // namespace formbench
