#include "formbench/experiment/claims.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <set>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/parallel_for.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/core/schema_version.hpp"
#include "formbench/experiment/manifest.hpp"
#include "formbench/experiment/output_folder.hpp"

namespace formbench {
namespace {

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
    case HoldsIf::kWithin: return "in";
  }
  return "?";
}

constexpr const char* kTrialLevel =
    "percentile; within each environment the trials of every method are resampled with replacement; the P, O "
    "and V cells of a run scored on every true cost (one trajectory) share the drawn trials";
constexpr const char* kEnvironmentLevel =
    "percentile; the claim's environments are resampled with replacement, then the trials within each drawn "
    "environment as at the trial level";
constexpr const char* kEnvironmentLevelTables =
    "percentile; the claim's environments are resampled with replacement, each cell at its recorded mean "
    "(the folder has no run records)";
constexpr const char* kSecondOpinion =
    "environment vote: the claim's value on each of its environments alone; it agrees when the claim holds in "
    "at least half of them";

nlohmann::json interval_json(const ClaimInterval& i) {
  if (!i.available)
    return {{"available", false}, {"low", nullptr}, {"high", nullptr}, {"undefined_resamples", 0}, {"confident", false}};
  return {{"available", true},
          {"low", number_json(i.interval.low)},
          {"high", number_json(i.interval.high)},
          {"undefined_resamples", i.interval.undefined},
          {"confident", i.confident}};
}

std::string interval_text(const ClaimInterval& i) {
  if (!i.available) return "n/a";
  return "[" + fixed(i.interval.low) + ", " + fixed(i.interval.high) + "]" + (i.confident ? "" : "?");
}

ClaimInterval interval_of(std::vector<double> samples, const ClaimResult& r, const HoldsRule& rule, double level) {
  ClaimInterval out;
  out.available = true;
  out.interval = percentile_interval(std::move(samples), level);
  out.confident = rule.settled(out.interval.low, out.interval.high, r.holds);
  return out;
}

/// The tables of a folder without run records: tables.json, else tables.csv. The zero rule's
/// resolution comes from tables.json (formbench.tables/2), else from the folder's claims.json of
/// formbench.claims/2 (written while the runs were there); `source` names the file that gave it.
Tables read_tables_only(const std::filesystem::path& folder, std::string& source) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path json_file = folder / "tables.json", csv_file = folder / "tables.csv";
  const bool json = fs::exists(json_file, ec);
  source = (json ? json_file : csv_file).string();
  Tables t;
  try {
    t = json ? tables_from_json(nlohmann::json::parse(read_file(json_file))) : tables_from_csv(read_file(csv_file));
  } catch (const std::exception& e) {
    throw InputError({source}, "", e.what());
  }
  if (json || !fs::exists(folder / "claims.json", ec)) return t;
  t.relative_rule = RelativeRule::lowest_positive();
  try {
    const nlohmann::json claims = nlohmann::json::parse(read_file(folder / "claims.json"));
    const std::optional<ParsedSchema> schema = parse_schema(claims.value("schema", ""));
    if (schema && schema->name == kClaimsSchema.name && schema->major > kClaimsSchema.major)
      throw InputError({(folder / "claims.json").string()}, "schema",
                       schema_problem(claims.value("schema", ""), kClaimsSchema, 1));
    if (schema && schema->name == kClaimsSchema.name && schema->major == 2 && claims.at("zero_rule").at("floor").is_number()) {
      t.relative_rule.floor = claims.at("zero_rule").at("floor").get<double>();
      t.relative_rule.basis = claims.at("zero_rule").at("basis").get<std::string>();
      source = (folder / "claims.json").string();
    }
  } catch (const std::exception& e) {
    throw InputError({(folder / "claims.json").string()}, "", e.what());
  }
  return t;
}

}  // namespace

bool HoldsRule::holds(double v) const {
  switch (kind) {
    case HoldsIf::kAtLeast: return v >= threshold;
    case HoldsIf::kAbove: return v > threshold;
    case HoldsIf::kAtMost: return v <= threshold;
    case HoldsIf::kBelow: return v < threshold;
    case HoldsIf::kWithin: return v >= low && v <= high;
  }
  return false;
}

bool HoldsRule::settled(double lo, double hi, bool verdict) const {
  if (!std::isfinite(lo) || !std::isfinite(hi)) return false;
  if (kind != HoldsIf::kWithin) return holds(lo) == verdict && holds(hi) == verdict;
  // A band: inside when both ends are; outside when the interval misses it on one side.
  return verdict ? holds(lo) && holds(hi) : (hi < low || lo > high);
}

void HoldsRule::read_field(YamlReader& c, const std::string& key) {
  if (c.has_map(key)) {
    if (c.has("threshold"))
      c.fail("threshold", key + " {...} states its own bound: remove threshold");
    YamlReader h = c.child(key);
    const std::vector<std::string> names = enum_names<HoldsIf>();
    int given = 0;
    for (const std::string& n : names) given += h.has(n) ? 1 : 0;
    if (given != 1) h.fail("", "needs exactly one of " + join(names));
    for (const std::string& n : names) {
      if (!h.has(n)) continue;
      kind = *enum_from_string<HoldsIf>(n);
      if (kind == HoldsIf::kWithin) {
        const std::vector<double> band = h.numbers(n, 2);
        low = band[0];
        high = band[1];
        if (!(low < high)) h.fail(n, "the band [low, high] needs low < high");
      } else {
        threshold = h.number(n);
      }
    }
    h.finish();
    return;
  }
  std::vector<std::string> one_sided = enum_names<HoldsIf>();
  one_sided.erase(std::remove(one_sided.begin(), one_sided.end(), to_string(HoldsIf::kWithin)), one_sided.end());
  if (c.has(key)) {
    YamlReader peek = c;  // a copy: the error below must not mark the key as read twice
    if (peek.string(key) == to_string(HoldsIf::kWithin))
      c.fail(key, "a band is written " + key + ": {within: [low, high]}");
  }
  kind = *enum_from_string<HoldsIf>(c.choice(key, one_sided));
  threshold = c.number("threshold");
}

nlohmann::json HoldsRule::write_field() const {
  if (kind == HoldsIf::kWithin) return {{to_string(kind), {low, high}}};
  return {{to_string(kind), threshold}};
}

void Claim::validate() const {
  if (id.empty()) throw FieldError("id", "must not be empty");
}

void ClaimsFile::validate() const {
  if (claims.empty()) throw FieldError("claims", "needs at least one claim");
  std::set<std::string> ids;
  for (std::size_t i = 0; i < claims.size(); ++i)
    if (!ids.insert(claims[i].id).second)
      throw FieldError("claims[" + std::to_string(i) + "].id", "claim id '" + claims[i].id + "' is given twice");
}

std::string HoldsRule::describe(int digits) const {
  // digits < 0: every number as the tables write it (format_number), for machine-read reports.
  auto show = [&](double v) { return digits < 0 ? format_number(v) : fixed(v, digits); };
  if (kind == HoldsIf::kWithin) return "in [" + show(low) + ", " + show(high) + "]";
  return std::string(symbol(kind)) + " " + show(threshold);
}

ClaimsFile load_claims_file(const std::filesystem::path& file, const Tables& tables) {
  YamlReader r(load_yaml_file(file), file.string());
  ClaimsFile out;
  FieldReader::read_into(r, out);
  out.file = file.string();
  // What needs more than the file: the paper's tables it names, and the folder's names.
  check_at(r, [&] {
    if (!out.paper_tables_file.empty()) {
      const std::filesystem::path p = (file.parent_path() / out.paper_tables_file).lexically_normal();
      if (const std::string problem = unreadable_file_reason(p); !problem.empty())
        throw FieldError("paper_tables", p.string() + ": " + problem);
      out.paper_tables = p;
    }
    for (std::size_t i = 0; i < out.claims.size(); ++i) {
      Claim& claim = out.claims[i];
      try {
        claim.parameters = resolve_claim_parameters(claim.fields, tables);
      } catch (const FieldError& e) {
        throw e.within("claims[" + std::to_string(i) + "].parameters");
      }
    }
  });
  return out;
}

ClaimsReport check_claims(const ClaimsFile& file, const Tables& tables, const std::vector<CellTrials>& trials,
                          bool trials_recorded) {
  ClaimsReport report;
  report.claims_file = file.file;
  report.bootstrap = file.bootstrap;
  report.relative_rule = tables.relative_rule;
  const std::size_t n = file.claims.size();
  const int resamples = file.bootstrap.resamples;

  // Resample k is seeded by k alone and writes only slot k: the threads change no value.
  const std::size_t count = static_cast<std::size_t>(std::max(resamples, 0));
  std::vector<std::vector<double>> trial_samples(n, std::vector<double>(trials_recorded ? count : 0)),
      environment_samples(n, std::vector<double>(count));
  if (trials_recorded)
    parallel_for(count, 0, [&](std::size_t k) {
      const Tables resampled = bootstrap_resample(tables, trials, file.bootstrap.seed, static_cast<int>(k));
      for (std::size_t i = 0; i < n; ++i)
        trial_samples[i][k] = file.claims[i].kind->value(resampled, file.claims[i].parameters);
    });
  // Claims over the same environments share their environment-level resamples.
  std::map<std::vector<std::string>, std::vector<std::size_t>> by_environments;
  for (std::size_t i = 0; i < n; ++i) by_environments[file.claims[i].parameters.environments].push_back(i);
  for (const auto& [environments, members] : by_environments)
    parallel_for(count, 0, [&](std::size_t k) {
      const Tables resampled =
          bootstrap_resample_environments(tables, trials, environments, file.bootstrap.seed, static_cast<int>(k));
      for (std::size_t i : members)
        environment_samples[i][k] = file.claims[i].kind->value(resampled, file.claims[i].parameters);
    });

  for (std::size_t i = 0; i < n; ++i) {
    const Claim& c = file.claims[i];
    ClaimResult r;
    r.claim = c;
    r.value = c.kind->value(tables, c.parameters);
    r.holds = c.rule.holds(r.value);
    if (trials_recorded) r.trials = interval_of(std::move(trial_samples[i]), r, c.rule, file.bootstrap.level);
    r.environments = interval_of(std::move(environment_samples[i]), r, c.rule, file.bootstrap.level);
    for (const std::string& e : c.parameters.environments) {
      ClaimParameters alone = c.parameters;
      alone.environments = {e};
      const double v = c.kind->value(tables, alone);
      r.vote.environments.push_back(e);
      r.vote.values.push_back(v);
      r.vote.holds_in.push_back(c.rule.holds(v));
      r.vote.holding += r.vote.holds_in.back() ? 1 : 0;
    }
    r.vote.holds = 2 * r.vote.holding >= static_cast<int>(r.vote.environments.size());
    for (const auto* names : {&c.parameters.methods, &c.parameters.others})
      for (const std::string& m : *names) r.totals[m] = relative_total(tables, m, c.parameters);
    if (c.required && !r.holds) report.required_hold = false;
    report.results.push_back(std::move(r));
  }
  return report;
}

ClaimsReport check_claims_on_folder(const std::filesystem::path& folder, const std::filesystem::path& claims_file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError({folder.string()}, "RESULT_DIR", fs::exists(folder, ec) ? "is not a folder" : "no such folder");
  ClaimsReport report;
  ClaimsFile file;
  Tables tables;
  const bool tables_only = !fs::exists(folder / "manifest.json", ec) &&
                           (fs::exists(folder / "tables.json", ec) || fs::exists(folder / "tables.csv", ec));
  if (!tables_only) {
    // A run folder (a folder with none of the files fails here, naming the manifest).
    const FolderRuns runs = read_folder_runs(folder);
    tables = build_tables(runs);
    file = load_claims_file(claims_file, tables);
    if (file.zero_rule != ZeroRule::kResolutionFloor) tables = build_tables(runs, file.zero_rule);
    report = check_claims(file, tables, collect_cell_trials(runs.true_costs, runs.environments, runs.methods, runs.runs));
    report.config_digest = runs.config_digest;
  } else {
    // Tables only (a study cell keeps no run records): each cell's mean stands for its trials.
    std::string source;
    tables = read_tables_only(folder, source);
    file = load_claims_file(claims_file, tables);
    const RelativeRule& recorded = tables.relative_rule;
    if (file.zero_rule == ZeroRule::kResolutionFloor && !(recorded.floor > 0))
      throw InputError({source}, "zero_rule",
                       "records no resolution floor (the steps of its trials): rebuild the tables with `formbench "
                       "tables` from the run records, or check them with a claims file whose zero_rule is "
                       "lowest_positive");
    tables.relative_rule = file.zero_rule == ZeroRule::kResolutionFloor
                               ? RelativeRule::resolution(recorded.floor, recorded.basis)
                               : RelativeRule::lowest_positive(recorded.floor, recorded.basis);
    derive_relative_costs(tables);
    std::vector<CellTrials> means;
    for (const TableCell& c : tables.cells)
      means.push_back(c.mean ? CellTrials{{*c.mean}, {0}, std::nullopt, c.failed} : CellTrials{{}, {}, std::nullopt, c.failed});
    report = check_claims(file, tables, means, false);
    report.source = "tables";
  }
  if (file.paper_tables) report.paper = compare_with_paper(load_paper_tables(*file.paper_tables), tables);
  report.folder = folder.string();
  return report;
}

std::string claims_to_json(const ClaimsReport& report) {
  nlohmann::json claims = nlohmann::json::array();
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    nlohmann::json totals = nlohmann::json::object();
    for (const auto& [m, v] : r.totals) totals[m] = number_json(v);
    nlohmann::json votes = nlohmann::json::object();
    for (std::size_t k = 0; k < r.vote.environments.size(); ++k) votes[r.vote.environments[k]] = number_json(r.vote.values[k]);
    const bool band = c.rule.kind == HoldsIf::kWithin;
    claims.push_back({{"id", c.id},
                      {"text", c.text},
                      {"aspect", c.aspect ? nlohmann::json(to_string(*c.aspect)) : nlohmann::json(nullptr)},
                      {"kind", c.kind->name()},
                      {"parameters", FieldWriter::to_json_fields(claim_parameter_fields(c.parameters, c.kind->form()))},
                      {"holds_if", to_string(c.rule.kind)},
                      {"threshold", band ? nlohmann::json(nullptr) : nlohmann::json(c.rule.threshold)},
                      {"band", band ? nlohmann::json({c.rule.low, c.rule.high}) : nlohmann::json(nullptr)},
                      {"required", c.required},
                      {"value", number_json(r.value)},
                      {"verdict", r.holds ? "holds" : "fails"},
                      {"trial_level", interval_json(r.trials)},
                      {"environment_level", interval_json(r.environments)},
                      {"environment_vote", {{"verdict", r.vote.holds ? "holds" : "fails"},
                                            {"holding", r.vote.holding},
                                            {"environments", r.vote.environments.size()},
                                            {"values", votes}}},
                      {"totals", totals}});
  }
  const RelativeRule& rule = report.relative_rule;
  // Paths relative to the folder (claims.json lives there), so the file reads the same in every
  // checkout; the folder itself by its name.
  const std::filesystem::path folder =
      std::filesystem::absolute(report.folder.empty() ? std::string(".") : report.folder).lexically_normal();
  const std::string folder_name = (folder.has_filename() ? folder : folder.parent_path()).filename().string();
  nlohmann::json paper = report.paper ? to_json(*report.paper) : nlohmann::json(nullptr);
  if (report.paper) paper["paper_tables"] = relative_to_folder(report.paper->paper_file, report.folder);
  nlohmann::json j = {
      {"schema", kClaimsSchema.text()},
      {"folder", folder_name},
      {"claims_file", relative_to_folder(report.claims_file, report.folder)},
      {"config_digest", report.config_digest},
      {"source", report.source},
      {"zero_rule", {{"name", to_string(rule.zero_rule)},
                     {"floor", rule.floor > 0 ? nlohmann::json(rule.floor) : nlohmann::json(nullptr)},
                     {"basis", rule.basis},
                     {"rule", rule.describe()}}},
      {"bootstrap", {{"resamples", report.bootstrap.resamples},
                     {"seed", report.bootstrap.seed},
                     {"level", report.bootstrap.level},
                     {"trial_level", report.source == "runs" ? kTrialLevel : "not available: the folder has no run records"},
                     {"environment_level", report.source == "runs" ? kEnvironmentLevel : kEnvironmentLevelTables}}},
      {"second_opinion", kSecondOpinion},
      {"required_hold", report.required_hold},
      {"claims", claims},
      {"paper_comparison", paper}};
  return j.dump(2) + "\n";
}

std::string claims_to_text(const ClaimsReport& report) {
  std::ostringstream os;
  const int percent = static_cast<int>(std::lround(100 * report.bootstrap.level));
  os << "claims of " << report.claims_file << " on " << report.folder
     << (report.source == "tables" ? " (tables only: no run records)" : "") << "\n"
     << "relative cost: " << report.relative_rule.describe() << "\n"
     << "bootstrap: " << report.bootstrap.resamples << " resamples per level, seed " << report.bootstrap.seed << ", "
     << percent << "% percentile intervals ('?': the interval crosses the bound)\n"
     << "  trials: " << (report.source == "runs" ? "the trials within each environment, paired where one trajectory gives P, O and V"
                                                 : "not available (no run records)") << "\n"
     << "  environments: the environments with replacement, then "
     << (report.source == "runs" ? "the trials within each" : "each cell at its mean") << "\n"
     << "second opinion: the claim on each environment alone, agreeing when it holds in at least half of them\n\n";
  std::size_t id_width = 5;
  for (const ClaimResult& r : report.results) id_width = std::max(id_width, r.claim.id.size());
  const int iw = static_cast<int>(id_width) + 2;
  os << std::left << std::setw(iw) << "claim" << std::setw(11) << "aspect" << std::setw(9) << "verdict"
     << std::setw(8) << "value" << std::setw(18) << "holds if" << std::setw(17)
     << (std::to_string(percent) + "% trials") << std::setw(17) << (std::to_string(percent) + "% environments")
     << std::setw(16) << "environment vote" << "  required\n";
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    const std::string vote = std::to_string(r.vote.holding) + " of " + std::to_string(r.vote.environments.size()) +
                             (r.vote.holds ? " holds" : " fails");
    os << std::setw(iw) << c.id << std::setw(11) << (c.aspect ? to_string(*c.aspect) : "-") << std::setw(9)
       << (r.holds ? "holds" : "fails") << std::setw(8) << fixed(r.value) << std::setw(18) << c.rule.describe()
       << std::setw(17) << interval_text(r.trials) << std::setw(17) << interval_text(r.environments)
       << std::setw(16) << vote << "  " << (c.required ? "yes" : "no") << "\n";
  }
  for (const ClaimResult& r : report.results) {
    const Claim& c = r.claim;
    os << "\n(" << c.id << ") " << c.text << "\n    " << c.kind->name() << " on "
       << (c.parameters.true_cost.is_every() ? std::string("every true cost") : c.parameters.true_cost.name())
       << ", relative-cost totals T:";
    for (const std::string& m : c.parameters.methods) os << " " << m << " " << fixed(r.totals.at(m));
    os << " |";
    for (const std::string& m : c.parameters.others) os << " " << m << " " << fixed(r.totals.at(m));
    os << "\n    value " << fixed(r.value, 3) << (r.holds ? " holds" : " fails") << " (" << c.rule.describe(3) << ")";
    const int undefined = (r.trials.available ? r.trials.interval.undefined : 0) + r.environments.interval.undefined;
    if (undefined) os << "; " << undefined << " resample(s) undefined";
    os << "\n    environment vote:";
    for (std::size_t k = 0; k < r.vote.environments.size(); ++k)
      os << " " << r.vote.environments[k] << " " << fixed(r.vote.values[k]) << (r.vote.holds_in[k] ? "" : " (fails)")
         << (k + 1 < r.vote.environments.size() ? "," : "");
    os << "\n";
  }
  int required = 0, required_holding = 0;
  for (const ClaimResult& r : report.results)
    if (r.claim.required) {
      ++required;
      required_holding += r.holds ? 1 : 0;
    }
  os << "\nrequired claims holding: " << required_holding << " of " << required << "\n";
  if (report.paper) os << "\n" << to_text(*report.paper);
  return os.str();
}

}  // namespace formbench
