// Claims as code (claims.hpp, claim_kinds.hpp, bootstrap.hpp, paper_tables.hpp,
// paper_comparison.hpp): every claim kind on hand-made tables, the shipped configs/claims/paper.yaml
// on the paper's own printed tables (configs/claims/paper_tables.yaml), bands, the two-level
// bootstrap (determinism, pairing, width), the environment vote, the comparison with the paper row
// by row, a tables-only folder, and the located errors of a claims file.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "source_dir.hpp"
#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/random.hpp"
#include "formbench/experiment/bootstrap.hpp"
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/paper_comparison.hpp"
#include "formbench/experiment/paper_tables.hpp"
#include "test_records.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

/// A run of `method` in `env` observing `cost` ("all": scored on every true cost).
RunRecord run(const std::string& env, const std::string& method, int trial,
               const std::map<std::string, double>& means, const std::string& cost = kRunEveryTrueCostWord) {
  return test::run_record(env, method, cost, trial, means);
}

/// A floor far below every mean of the hand-made tables: the paper's rule, nowhere binding.
const RelativeRule kFine = RelativeRule::resolution(1e-9, "test");

const PaperTables& paper() {
  static const PaperTables p = load_paper_tables(kSource / "configs/claims/paper_tables.yaml");
  return p;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("formbench-claims-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

ClaimParameters scope(const Tables& t, const std::string& cost, std::vector<std::string> methods,
                      std::vector<std::string> others) {
  ClaimParameters p;
  p.true_cost = CostSelector::from_word(cost);
  p.environments = t.environments;
  p.methods = std::move(methods);
  p.others = std::move(others);
  return p;
}

/// A claims file of one claim "lead": B's lead_margin over A and C on cost p, holding by `rule`.
ClaimsFile lead_claim_file(const Tables& t, HoldsRule rule, int resamples) {
  ClaimsFile f;
  f.bootstrap.resamples = resamples;
  Claim c;
  c.id = "lead";
  c.kind = find_claim_kind("lead_margin");
  c.parameters = scope(t, "p", {"B"}, {"A", "C"});
  c.rule = rule;
  f.claims = {c};
  return f;
}

/// Two environments, three methods; protection means chosen so the totals are easy by hand:
///   e1: A 1, B 2, C 4  -> relative 1, 2, 4
///   e2: A 3, B 1, C 2  -> relative 3, 1, 2
/// T: A 4, B 3, C 6.
std::vector<RunRecord> small_runs() {
  return {run("e1", "A", 0, {{"p", 1}}), run("e1", "B", 0, {{"p", 2}}), run("e1", "C", 0, {{"p", 4}}),
          run("e2", "A", 0, {{"p", 3}}), run("e2", "B", 0, {{"p", 1}}), run("e2", "C", 0, {{"p", 2}})};
}
Tables small_tables() { return build_tables({"p"}, {"e1", "e2"}, {"A", "B", "C"}, small_runs(), kFine); }
std::vector<CellTrials> small_trials() { return collect_cell_trials({"p"}, {"e1", "e2"}, {"A", "B", "C"}, small_runs()); }

std::string error_of(const std::string& name, const std::string& yaml, const Tables& t) {
  try {
    load_claims_file(write_temp(name, yaml), t);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("claims: the paper's tables are read as printed, Table 2's typo corrected", "[claims][paper]") {
  const PaperTables& p = paper();
  REQUIRE(p.methods == std::vector<std::string>{"FP-AW", "FP", "FS", "AF"});
  REQUIRE(p.environments.size() == 4);
  REQUIRE(p.true_costs.size() == 3);
  // Table 2's P rows are Table 1's rows, except the printed Env 3 row (a typo: Env 2's FS and AF).
  for (std::size_t e = 0; e < 4; ++e) {
    INFO("environment " << p.environments[e]);
    CHECK((p.table2[e][p.table1_cost] == p.table1[e]) == (p.environments[e] != "env3"));
    CHECK(p.relative[e][p.table1_cost] == p.table1[e]);
  }
  CHECK(p.table2[2][0] == std::vector<double>{1.18, 1.00, 4.21, 11.40});
  REQUIRE(p.corrections.size() == 1);
  // The printed Total Sum rows add the corrected rows (within the printed precision per cell),
  // and not the printed typo: FS 47.45 and AF 43.86 with it.
  const Tables t = paper_relative_tables(p);
  for (std::size_t m = 0; m < 4; ++m) {
    const std::string& method = p.methods[m];
    INFO(method);
    CHECK(std::fabs(*t.find_total("protection", method)->relative - p.table1_total[m]) <= 4 * 0.005 + 1e-9);
    CHECK(std::fabs(*t.find_overall(method)->relative - p.table2_total[m]) <= 12 * 0.005 + 1e-9);
    double printed = 0;
    for (std::size_t e = 0; e < 4; ++e)
      for (std::size_t c = 0; c < 3; ++c) printed += p.table2[e][c][m];
    if (method == "FS" || method == "AF") CHECK(std::fabs(printed - p.table2_total[m]) > 1.0);
  }
  // Each row's best is 1.00 exactly, so the relative costs are the printed values.
  CHECK(*t.find("obstacle", "env4", "FP")->relative == 27.21);
  CHECK(*t.find("violation", "env2", "FP")->relative == 1.0);
  // The draft table's columns FP, FP-R are FP-AW, FP: env3's P row is printed 0.13, 0.04.
  CHECK(p.raw_printed_columns == std::vector<std::string>{"FP", "FP-R", "FS", "AF"});
  CHECK(p.raw[2][0] == std::vector<double>{0.13, 0.04, 0.57, 0.41});
}

TEST_CASE("claims: on the paper's own tables every claim holds, direction and magnitude", "[claims][paper]") {
  const Tables t = paper_relative_tables(paper());
  // T2 over every environment is the ALL total of the tables bit for bit (same summation order).
  for (const std::string m : {"FP-AW", "FP", "FS", "AF"})
    CHECK(relative_total(t, m, scope(t, "ALL", {m}, {})) == *t.find_overall(m)->relative);

  const ClaimsFile file = load_claims_file(kSource / "configs/claims/paper.yaml", t);
  CHECK(file.bootstrap.resamples == 2000);
  CHECK(file.zero_rule == ZeroRule::kResolutionFloor);
  REQUIRE(file.paper_tables);
  CHECK(fs::equivalent(*file.paper_tables, kSource / "configs/claims/paper_tables.yaml"));
  // The paper's values (two decimals) and the environment vote's count of environments holding.
  const std::map<std::string, std::pair<double, int>> expected = {
      {"a-direction", {1 - 5.02 / 15.18, 4}},  // the closest pair: FP-AW against FS
      {"a-magnitude", {0.77, 4}},
      {"b-direction", {1 - 27.00 / 40.22, 3}},  // against AF; env4: AF's 7.17 beats FP-AW's 12.63
      {"b-magnitude", {1 - 27.00 / 40.22, 2}},  // env2 0.35 and env3 0.29 inside; env1 0.64, env4 -0.76 not
      {"c", {82.98 / 46.36, 4}},
      {"d", {5.02 / 4.22, 3}}};                 // env2: 1.80
  REQUIRE(file.claims.size() == expected.size());
  std::map<std::string, int> aspects;
  for (const Claim& c : file.claims) {
    INFO("claim " << c.id);
    CHECK(c.required);
    REQUIRE(c.aspect);
    ++aspects[to_string(*c.aspect)];
    const double v = c.kind->value(t, c.parameters);
    CHECK(std::fabs(v - expected.at(c.id).first) < 0.005);
    CHECK(c.rule.holds(v));
  }
  CHECK(aspects == std::map<std::string, int>{{"direction", 3}, {"magnitude", 3}});
  // The whole check: every claim holds, and the second opinion agrees with every one.
  const Tables printed = paper_relative_tables(paper());
  std::vector<CellTrials> one_each;
  for (const TableCell& c : printed.cells) one_each.push_back({{*c.mean}, {0}, CostSelector::every(), 0});
  ClaimsFile quick = file;
  quick.bootstrap.resamples = 50;
  const ClaimsReport report = check_claims(quick, printed, one_each);
  CHECK(report.required_hold);
  for (const ClaimResult& r : report.results) {
    INFO("claim " << r.claim.id);
    CHECK(r.holds);
    CHECK(r.vote.holds);
    CHECK(r.vote.holding == expected.at(r.claim.id).second);
  }
  // The bands are two-sided: the magnitudes of results/paper's readings (b: 0.96, d: 0.23) fail.
  const auto band = [&](const std::string& id) {
    for (const Claim& c : file.claims)
      if (c.id == id) return c.rule;
    FAIL("no claim " << id);
    return HoldsRule{};
  };
  CHECK(band("a-magnitude").kind == HoldsIf::kWithin);
  CHECK_FALSE(band("a-magnitude").holds(0.95));
  CHECK_FALSE(band("b-magnitude").holds(0.96));
  CHECK_FALSE(band("d").holds(0.23));
  CHECK(band("d").holds(1.0 / 1.25));
  CHECK(band("d").holds(1.25));
}

TEST_CASE("claims: the mean rank would call FP not worst on the paper's Table 2", "[claims][paper]") {
  // Why the mean rank is no longer the second opinion: FP 2.42 against FS 2.96 and AF 2.88 on the
  // paper's own tables, where the claim holds by the paper's metric (82.98 against 46.36).
  const Tables t = paper_relative_tables(paper());
  CHECK(*t.find_overall("FP")->mean_rank == Approx(29.0 / 12));
  CHECK(*t.find_overall("FS")->mean_rank == Approx(35.5 / 12));
  CHECK(*t.find_overall("FP")->mean_rank < *t.find_overall("FS")->mean_rank);
  // Another bounded metric, the geometric mean of the relative costs (the sum of their logs),
  // ranks FS worst too: 12.96 against FP's 12.40 (docs/results.md, "The second opinion").
  auto log_sum = [&](const std::string& m) {
    double s = 0;
    for (const TableCell& c : t.cells)
      if (c.method == m) s += std::log(*c.relative);
    return s;
  };
  CHECK(log_sum("FS") == Approx(12.96).margin(0.005));
  CHECK(log_sum("FP") == Approx(12.40).margin(0.005));
}

TEST_CASE("claims: each kind's value on a hand-made table", "[claims]") {
  const Tables t = small_tables();
  SECTION("mean_reduction and least_reduction") {
    const ClaimParameters p = scope(t, "p", {"A", "B"}, {"C"});
    // ((1 - 4/6) + (1 - 3/6)) / 2 and min(1 - 4/6, 1 - 3/6)
    CHECK(find_claim_kind("mean_reduction")->value(t, p) == Approx((1.0 / 3 + 0.5) / 2));
    CHECK(find_claim_kind("least_reduction")->value(t, p) == Approx(1.0 / 3));
    CHECK(find_claim_kind("least_reduction")->value(t, scope(t, "p", {"A", "C"}, {"B"})) == Approx(1 - 6.0 / 3));
  }
  SECTION("lead_margin") {
    const ClaimKind* k = find_claim_kind("lead_margin");
    CHECK(k->value(t, scope(t, "p", {"B"}, {"A", "C"})) == Approx(1 - 3.0 / 4));  // min(1/4, 1/2)
    CHECK(k->value(t, scope(t, "p", {"A"}, {"B", "C"})) == Approx(1 - 4.0 / 3));  // negative: B is lower
  }
  SECTION("worst_ratio") {
    const ClaimKind* k = find_claim_kind("worst_ratio");
    CHECK(k->value(t, scope(t, "p", {"C"}, {"A", "B"})) == Approx(6.0 / 4));
    CHECK(k->value(t, scope(t, "p", {"B"}, {"A", "C"})) == Approx(3.0 / 6));
  }
  SECTION("ratio") { CHECK(find_claim_kind("ratio")->value(t, scope(t, "p", {"A"}, {"B"})) == Approx(4.0 / 3)); }
  SECTION("environments restrict the sums") {
    ClaimParameters p = scope(t, "p", {"A"}, {"B"});
    p.environments = {"e2"};
    CHECK(relative_total(t, "A", p) == Approx(3.0));
  }
}

TEST_CASE("claims: bands and one-sided bounds, their verdicts and confidence", "[claims]") {
  HoldsRule band{HoldsIf::kWithin, 0, 0.65, 0.85};
  CHECK(band.holds(0.65));
  CHECK(band.holds(0.85));
  CHECK_FALSE(band.holds(0.9));
  CHECK_FALSE(band.holds(0.6));
  CHECK(band.settled(0.7, 0.8, true));
  CHECK_FALSE(band.settled(0.7, 0.9, true));   // reaches out of the band
  CHECK(band.settled(0.9, 1.0, false));        // wholly above
  CHECK(band.settled(0.1, 0.2, false));        // wholly below
  CHECK_FALSE(band.settled(0.5, 0.9, false));  // holds the band: some values would hold
  CHECK_FALSE(band.settled(NAN, 0.8, true));
  CHECK(band.describe() == "in [0.65, 0.85]");
  const HoldsRule above{HoldsIf::kAbove, 1.0, 0, 0};
  CHECK(above.settled(1.1, 2.0, true));
  CHECK_FALSE(above.settled(0.9, 2.0, true));
  CHECK(above.describe() == "> 1.00");

  const Tables t = small_tables();
  const fs::path file = write_temp("bands.yaml", R"(
bootstrap: {resamples: 20, seed: 3, level: 0.9}
claims:
  - {id: band, text: "B leads by a quarter", aspect: magnitude, kind: lead_margin,
     parameters: {true_cost: p, method: B}, holds_if: {within: [0.2, 0.3]}, required: true}
  - {id: map, text: "B leads", aspect: direction, kind: lead_margin, parameters: {true_cost: p, method: B},
     holds_if: {above: 0}, required: true}
  - {id: old, text: "the first version's form", kind: lead_margin, parameters: {true_cost: p, method: B},
     threshold: 0.5, holds_if: at_least, required: false}
)");
  const ClaimsFile f = load_claims_file(file, t);
  REQUIRE(f.claims.size() == 3);
  CHECK(f.claims[0].rule.kind == HoldsIf::kWithin);
  CHECK(f.claims[0].rule.low == 0.2);
  CHECK(f.claims[0].rule.high == 0.3);
  CHECK(f.claims[1].rule.kind == HoldsIf::kAbove);
  CHECK(f.claims[2].rule.kind == HoldsIf::kAtLeast);
  CHECK(f.claims[2].rule.threshold == 0.5);
  CHECK_FALSE(f.claims[2].aspect);
  const ClaimsReport r = check_claims(f, t, small_trials());
  CHECK(r.results[0].holds);        // 0.25 in [0.2, 0.3]
  CHECK(r.results[1].holds);
  CHECK_FALSE(r.results[2].holds);  // 0.25 < 0.5
  CHECK(r.required_hold);
  const auto j = nlohmann::json::parse(claims_to_json(r));
  CHECK(j["schema"] == "formbench.claims/2.1");
  CHECK(j["claims"][0]["holds_if"] == "within");
  CHECK(j["claims"][0]["band"] == nlohmann::json({0.2, 0.3}));
  CHECK(j["claims"][0]["threshold"].is_null());
  CHECK(j["claims"][0]["aspect"] == "magnitude");
  CHECK(j["claims"][2]["threshold"] == 0.5);
  CHECK(j["claims"][2]["aspect"].is_null());
  CHECK(j["claims"][0]["parameters"]["others"] == nlohmann::json({"A", "C"}));
  CHECK(j["zero_rule"]["name"] == "resolution_floor");
  CHECK(claims_to_text(r).find("required claims holding: 2 of 2") != std::string::npos);
  CHECK(claims_to_text(r).find("in [0.20, 0.30]") != std::string::npos);
}

TEST_CASE("claims: the environment vote checks the claim on each environment alone", "[claims]") {
  // e1: B's margin over A and C is 1 - 2/1 < 0 (A is lower); e2: 1 - 1/2 = 0.5.
  const Tables t = small_tables();
  ClaimsFile f = lead_claim_file(t, {HoldsIf::kAbove, 0, 0, 0}, 10);
  const ClaimResult r = check_claims(f, t, small_trials()).results[0];
  CHECK(r.holds);  // on the totals: 0.25
  REQUIRE(r.vote.values.size() == 2);
  CHECK(r.vote.values[0] == Approx(-1.0));
  CHECK(r.vote.values[1] == Approx(0.5));
  CHECK(r.vote.holding == 1);
  CHECK(r.vote.holds);  // one of two: at least half
  f.claims[0].rule = {HoldsIf::kAbove, 0.6, 0, 0};
  CHECK_FALSE(check_claims(f, t, small_trials()).results[0].vote.holds);
  const auto j = nlohmann::json::parse(claims_to_json(check_claims(f, t, small_trials())));
  CHECK(j["claims"][0]["environment_vote"]["holding"] == 0);
  CHECK(j["claims"][0]["environment_vote"]["values"]["e2"] == Approx(0.5));
}

TEST_CASE("claims: one trial per cell makes the trial-level interval the point", "[claims][bootstrap]") {
  const Tables t = small_tables();
  const ClaimsFile f = lead_claim_file(t, {HoldsIf::kAtLeast, 0.2, 0, 0}, 30);
  const ClaimResult r = check_claims(f, t, small_trials()).results[0];
  CHECK(r.trials.available);
  CHECK(r.trials.interval.low == r.value);
  CHECK(r.trials.interval.high == r.value);
  CHECK(r.trials.confident);
  // Resampling the two environments can draw e1 twice (margin -1) or e2 twice (0.5).
  CHECK(r.environments.interval.low < r.value);
  CHECK(r.environments.interval.high > r.value);
  CHECK_FALSE(r.environments.confident);
}

namespace {
/// Environments that differ a lot (e added to B), trials that differ little (U / 10):
///   A ~ 1 + U/10,  B ~ 1.5 + e + U/10,  C ~ 10 + U/10  in environment e = 0 .. n_env - 1.
std::pair<Tables, std::vector<CellTrials>> spread(int n_env, int trials, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<RunRecord> runs;
  std::vector<std::string> envs;
  for (int e = 0; e < n_env; ++e) {
    envs.push_back("e" + std::to_string(e));
    for (int k = 0; k < trials; ++k) {
      runs.push_back(run(envs.back(), "A", k, {{"p", 1 + rng.uniform01() / 10}}));
      runs.push_back(run(envs.back(), "B", k, {{"p", 1.5 + e + rng.uniform01() / 10}}));
      runs.push_back(run(envs.back(), "C", k, {{"p", 10 + rng.uniform01() / 10}}));
    }
  }
  const std::vector<std::string> costs = {"p"}, methods = {"A", "B", "C"};
  return {build_tables(costs, envs, methods, runs, kFine), collect_cell_trials(costs, envs, methods, runs)};
}

ClaimsFile one_claim(int resamples, std::uint64_t seed, const Tables& t) {
  ClaimsFile f;
  f.bootstrap = {resamples, seed, 0.95};
  Claim c;
  c.id = "x";
  c.kind = find_claim_kind("lead_margin");
  c.parameters = scope(t, "p", {"A"}, {"B", "C"});
  c.rule = {HoldsIf::kAtLeast, 0.2, 0, 0};
  c.required = true;
  f.claims.push_back(c);
  return f;
}
}  // namespace

TEST_CASE("claims: the two-level bootstrap is deterministic and the environment level is wider here",
          "[claims][bootstrap]") {
  const auto [t, trials] = spread(5, 6, 11);
  const ClaimsReport a = check_claims(one_claim(400, 7, t), t, trials);
  const ClaimsReport b = check_claims(one_claim(400, 7, t), t, trials);
  CHECK(claims_to_json(a) == claims_to_json(b));
  const ClaimsReport other = check_claims(one_claim(400, 8, t), t, trials);
  CHECK(other.results[0].trials.interval.low != a.results[0].trials.interval.low);
  CHECK(other.results[0].environments.interval.low != a.results[0].environments.interval.low);
  // A resample depends on its index and the seed only, not on which were drawn before it.
  CHECK(tables_to_csv(bootstrap_resample(t, trials, 7, 123)) ==
        tables_to_csv((bootstrap_resample(t, trials, 7, 5), bootstrap_resample(t, trials, 7, 123))));
  const std::vector<std::string>& envs = t.environments;
  CHECK(tables_to_csv(bootstrap_resample_environments(t, trials, envs, 7, 9)) ==
        tables_to_csv((bootstrap_resample_environments(t, trials, envs, 7, 2),
                       bootstrap_resample_environments(t, trials, envs, 7, 9))));
  CHECK(tables_to_csv(bootstrap_resample_environments(t, trials, envs, 7, 1)) !=
        tables_to_csv(bootstrap_resample_environments(t, trials, envs, 7, 2)));

  // A's margin over B moves with which environments are drawn (B's gap grows with e), hardly
  // with which trials: the environment level is the wider.
  const ClaimResult& r = a.results[0];
  CHECK(r.trials.interval.low <= r.value);
  CHECK(r.value <= r.trials.interval.high);
  CHECK(r.environments.interval.low <= r.value);
  CHECK(r.value <= r.environments.interval.high);
  const double trial_width = r.trials.interval.high - r.trials.interval.low;
  const double environment_width = r.environments.interval.high - r.environments.interval.low;
  CHECK(environment_width >= trial_width);
  CHECK(environment_width > 3 * trial_width);
  // An environment-level resample's environments are the claim's, each slot a drawn one.
  const Tables drawn = bootstrap_resample_environments(t, trials, {"e0", "e4"}, 7, 3);
  CHECK(drawn.environments == std::vector<std::string>{"e0", "e4"});
  CHECK_THROWS(bootstrap_resample_environments(t, trials, {"nowhere"}, 7, 3));
}

TEST_CASE("claims: the bootstrap pairs the cells of one trajectory, not those of separate runs",
          "[claims][bootstrap]") {
  // S runs once per trial scored on both costs ("all"): its o is always 10 x its p. M observes the
  // cost, one run per cost and trial: its o runs are other trajectories. (Powers of 1.7: two
  // different draws rarely have the same mean.)
  std::vector<RunRecord> runs;
  for (int k = 0; k < 8; ++k) {
    const double v = std::pow(1.7, k);
    runs.push_back(run("e", "S", k, {{"p", v}, {"o", 10.0 * v}}));
    runs.push_back(run("e", "M", k, {{"p", v}, {"o", 99}}, "p"));
    runs.push_back(run("e", "M", k, {{"p", 99}, {"o", 10.0 * v}}, "o"));
  }
  const std::vector<std::string> costs = {"p", "o"}, envs = {"e"}, methods = {"S", "M"};
  const Tables t = build_tables(costs, envs, methods, runs, kFine);
  const std::vector<CellTrials> trials = collect_cell_trials(costs, envs, methods, runs);
  CHECK(trials[0].runs_true_cost == CostSelector::every());
  CHECK(trials[1].runs_true_cost == CostSelector::one("p"));
  CHECK(trials[3].runs_true_cost == CostSelector::one("o"));
  CHECK(trials[0].trial_ids == std::vector<int>{0, 1, 2, 3, 4, 5, 6, 7});
  int unpaired = 0;
  for (int k = 0; k < 20; ++k)
    for (const Tables& r : {bootstrap_resample(t, trials, 3, k), bootstrap_resample_environments(t, trials, envs, 3, k)}) {
      CHECK(*r.find("o", "e", "S")->mean == Approx(10 * *r.find("p", "e", "S")->mean));
      unpaired += *r.find("o", "e", "M")->mean != Approx(10 * *r.find("p", "e", "M")->mean) ? 1 : 0;
    }
  CHECK(unpaired > 30);  // M's two costs are drawn apart (a tie of both draws is rare)
}

TEST_CASE("claims: percentile intervals interpolate and skip undefined values", "[claims][bootstrap]") {
  const PercentileInterval i = percentile_interval({4, 1, 3, 2, 5}, 0.5);  // quantiles 0.25, 0.75
  CHECK(i.low == Approx(2.0));
  CHECK(i.high == Approx(4.0));
  const PercentileInterval u = percentile_interval({1, NAN, 3, INFINITY}, 1.0 - 1e-12);
  CHECK(u.undefined == 2);
  CHECK(u.low == Approx(1.0));
  CHECK(u.high == Approx(3.0));
}

TEST_CASE("claims: Kendall's tau-b", "[claims][paper]") {
  CHECK(kendall_tau_b({1, 2, 3, 4}, {10, 20, 30, 40}) == 1.0);
  CHECK(kendall_tau_b({1, 2, 3, 4}, {4, 3, 2, 1}) == -1.0);
  // One discordant pair of six: (5 - 1) / 6.
  CHECK(kendall_tau_b({1, 2, 3, 4}, {1, 2, 4, 3}) == Approx(4.0 / 6));
  // Ties: x = (1, 1, 2), y = (1, 2, 3): pairs 3, ties in x 1; concordant 2: 2 / sqrt(2 * 3).
  CHECK(kendall_tau_b({1, 1, 2}, {1, 2, 3}) == Approx(2 / std::sqrt(6.0)));
  CHECK(std::isnan(kendall_tau_b({1, 1, 1}, {1, 2, 3})));
  CHECK_THROWS(kendall_tau_b({1, 2}, {1}));
}

TEST_CASE("claims: a folder against the paper's tables, row by row", "[claims][paper]") {
  // A constructed folder with two of the paper's environments and one of its own: env1's means are
  // the paper's relative costs (so its best and order agree), env2's reverse the paper's order.
  const PaperTables& p = paper();
  std::vector<RunRecord> runs;
  const std::vector<std::string> costs = {"protection", "obstacle_within_radius", "violation"};
  for (std::size_t m = 0; m < 4; ++m) {
    std::map<std::string, double> env1, env2, other;
    for (std::size_t c = 0; c < 3; ++c) {
      env1[costs[c]] = 0.01 * p.relative[0][c][m];
      env2[costs[c]] = 1.0 / p.relative[1][c][m];  // order reversed
      other[costs[c]] = 1.0;
    }
    runs.push_back(run("env1", p.methods[m], 0, env1));
    runs.push_back(run("env2", p.methods[m], 0, env2));
    runs.push_back(run("mine", p.methods[m], 0, other));
  }
  const Tables ours = build_tables(costs, {"env1", "env2", "mine"}, p.methods, runs, kFine);
  const PaperComparison c = compare_with_paper(p, ours);
  REQUIRE(c.applicable);
  REQUIRE(c.rows.size() == 6);
  CHECK(c.missing == std::vector<std::string>{"env3 P", "env3 O", "env3 V", "env4 P", "env4 O", "env4 V"});
  CHECK(c.rows[1].true_cost == "obstacle_within_radius");  // O matches the folder's obstacle reading
  for (int k = 0; k < 3; ++k) {
    INFO("env1 row " << k);
    CHECK(c.rows[k].agree);
    CHECK(c.rows[k].tau_b == Approx(1.0));
    CHECK(c.rows[k].our_best == c.rows[k].paper_best);
  }
  // env2 V: the paper's 1.07, 1.00, 1.17, 2.03 reversed: AF best where the paper has FP.
  CHECK_FALSE(c.rows[5].agree);
  CHECK(c.rows[5].paper_best == std::vector<std::string>{"FP"});
  CHECK(c.rows[5].our_best == std::vector<std::string>{"AF"});
  CHECK(c.rows[5].tau_b == Approx(-1.0));
  CHECK(c.agreeing == 3);
  CHECK(c.table1_rows == 2);
  CHECK(c.table1_agreeing == 1);
  CHECK(c.mean_tau_b == Approx(0.0));
  CHECK(c.summary().rfind("best method agrees in 3 of 6 rows (Table 1: 1 of 2)", 0) == 0);
  // Totals over the rows compared, side by side; the printed Total Sum only with every row.
  CHECK(c.paper_table1[0] == Approx(1.00 + 1.80));
  CHECK(c.our_table1[0] == Approx(*ours.find("protection", "env1", "FP-AW")->relative +
                                  *ours.find("protection", "env2", "FP-AW")->relative));
  CHECK(c.printed_table1.empty());
  // Our raw means beside the draft table's.
  CHECK(*c.rows[0].our_means[0] == Approx(0.01));
  CHECK(c.rows[0].paper_raw == std::vector<double>{0.05, 0.10, 0.45, 0.46});
  const auto j = to_json(c);
  CHECK(j["best_agrees"] == 3);
  CHECK(j["rows"][5]["best_agrees"] == false);
  CHECK(j["totals"]["table1"]["paper_printed"].is_null());
  const std::string text = to_text(c);
  CHECK(text.find("best method agrees in 3 of 6 rows") != std::string::npos);
  CHECK(text.find("env2 V (violation)") != std::string::npos);
  CHECK(text.find("Average True Cost") != std::string::npos);

  // The paper's own tables agree with themselves everywhere, and show the printed totals.
  const PaperComparison self = compare_with_paper(p, paper_relative_tables(p));
  CHECK(self.agreeing == 12);
  CHECK(self.mean_tau_b == Approx(1.0));
  CHECK(self.pooled_tau_b == Approx(1.0));
  CHECK(self.printed_table2 == p.table2_total);
  // Without one of the paper's methods there is nothing to compare.
  const Tables three = build_tables({"protection"}, {"env1"}, {"FP-AW", "FS", "AF"},
                                    {run("env1", "FP-AW", 0, {{"protection", 1}}), run("env1", "FS", 0, {{"protection", 2}}),
                                     run("env1", "AF", 0, {{"protection", 3}})},
                                    kFine);
  const PaperComparison none = compare_with_paper(p, three);
  CHECK_FALSE(none.applicable);
  CHECK(none.reason.find("no method 'FP'") != std::string::npos);
}

TEST_CASE("claims: a folder holding tables.json only is checked from its means", "[claims]") {
  const Tables t = small_tables();
  const fs::path dir = fs::temp_directory_path() / ("formbench-claims-tables-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "tables.json") << tables_to_json(t);
  const fs::path file = write_temp("tables-only.yaml", R"(
bootstrap: {resamples: 40}
claims:
  - {id: lead, text: "B leads", kind: lead_margin, parameters: {true_cost: p, method: B},
     holds_if: {above: 0}, required: true}
)");
  const ClaimsReport r = check_claims_on_folder(dir, file);
  CHECK(r.source == "tables");
  CHECK(r.results[0].value == Approx(0.25));
  CHECK_FALSE(r.results[0].trials.available);
  CHECK(r.results[0].environments.available);
  CHECK(r.relative_rule.floor == 1e-9);
  const auto j = nlohmann::json::parse(claims_to_json(r));
  CHECK(j["claims"][0]["trial_level"]["available"] == false);
  CHECK(j["source"] == "tables");
  // A tables.json of the first schema records no floor: the default rule cannot be applied.
  nlohmann::json old = nlohmann::json::parse(tables_to_json(t));
  old["schema"] = "formbench.tables/1";
  old.erase("zero_rule");
  std::ofstream(dir / "tables.json") << old.dump();
  CHECK_THROWS_WITH(check_claims_on_folder(dir, file), Catch::Contains("records no resolution floor"));
  const fs::path lowest = write_temp("lowest.yaml", "zero_rule: lowest_positive\nclaims:\n"
                                                    "  - {id: lead, text: t, kind: lead_margin, parameters: {true_cost: p, "
                                                    "method: B}, holds_if: {above: 0}, required: true}\n");
  CHECK(check_claims_on_folder(dir, lowest).results[0].value == Approx(0.25));
  CHECK_THROWS_AS(check_claims_on_folder(dir / "nowhere", file), InputError);
  // A study cell keeps tables.csv and claims.json only: the resolution comes from its claims.json.
  fs::remove(dir / "tables.json");
  std::ofstream(dir / "tables.csv") << tables_to_csv(t);
  CHECK_THROWS_WITH(check_claims_on_folder(dir, file), Catch::Contains("tables.csv") && Catch::Contains("records no resolution floor"));
  std::ofstream(dir / "claims.json") << claims_to_json(r);
  const ClaimsReport from_csv = check_claims_on_folder(dir, file);
  CHECK(from_csv.relative_rule.floor == 1e-9);
  CHECK(from_csv.results[0].value == Approx(0.25));
  CHECK(claims_to_json(from_csv) == claims_to_json(r));
}

TEST_CASE("claims: a claims file's errors name the file, line and field", "[claims][input]") {
  const Tables t = small_tables();
  const std::string head = "claims:\n  - id: x\n    text: t\n";
  const std::string tail = "    threshold: 1\n    holds_if: at_least\n    required: true\n";
  const std::string unknown_method =
      error_of("m.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: Z}\n" + tail, t);
  CHECK(unknown_method.find("m.yaml:5") != std::string::npos);
  CHECK(unknown_method.find("reference") != std::string::npos);
  CHECK(unknown_method.find("'Z' is not a method of the result folder (methods: A, B, C)") != std::string::npos);
  const std::string unknown_cost =
      error_of("c.yaml", head + "    kind: ratio\n    parameters: {true_cost: q, method: A, reference: B}\n" + tail, t);
  CHECK(unknown_cost.find("c.yaml:5") != std::string::npos);
  CHECK(unknown_cost.find("'q' is not a true cost") != std::string::npos);
  const std::string unknown_env = error_of(
      "e.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, environments: [e9]}\n" + tail, t);
  CHECK(unknown_env.find("'e9' is not an environment") != std::string::npos);
  const std::string unknown_kind = error_of("k.yaml", head + "    kind: telepathy\n    parameters: {}\n" + tail, t);
  CHECK(unknown_kind.find("k.yaml:4") != std::string::npos);
  CHECK(unknown_kind.find("kind") != std::string::npos);
  const std::string extra = error_of(
      "x.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, colour: red}\n" + tail, t);
  CHECK(extra.find("colour") != std::string::npos);
  // rank_tolerance went with the mean-rank opinion: an unknown key now.
  const std::string rank = error_of(
      "r.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, rank_tolerance: 0.5}\n" + tail, t);
  CHECK(rank.find("rank_tolerance") != std::string::npos);
  const std::string malformed = error_of("y.yaml", "claims: [\n  - {id: x\n", t);
  CHECK(malformed.find("y.yaml") != std::string::npos);
  const std::string twice = error_of(
      "t.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n" + tail +
                    "  - id: x\n    text: t\n    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n" + tail, t);
  CHECK(twice.find("given twice") != std::string::npos);
  CHECK(twice.find("t.yaml:9:") != std::string::npos);  // the second claim's id
  CHECK(twice.find("field 'claims[1].id'") != std::string::npos);
  // A list given empty is not a list left out (which means every environment, or every other method).
  const std::string no_env = error_of(
      "n.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, environments: []}\n" + tail, t);
  CHECK(no_env.find("n.yaml:5") != std::string::npos);
  CHECK(no_env.find("field 'claims[0].parameters.environments': needs at least one environment") != std::string::npos);
  const std::string no_others = error_of(
      "o.yaml", head + "    kind: lead_margin\n    parameters: {true_cost: p, method: A, others: []}\n" + tail, t);
  CHECK(no_others.find("field 'claims[0].parameters.others': needs at least one method") != std::string::npos);
  const std::string level = error_of("l.yaml", "bootstrap: {level: 1}\n" + head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n" + tail, t);
  CHECK(level.find("l.yaml:1") != std::string::npos);
  CHECK(level.find("field 'bootstrap.level': must lie in (0, 1), got 1") != std::string::npos);
  const std::string params = "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n";
  const std::string bad_holds = error_of("h.yaml", head + params + "    threshold: 1\n    holds_if: roughly\n    required: true\n", t);
  CHECK(bad_holds.find("h.yaml:7") != std::string::npos);
  // Bands: low < high, one bound only, no threshold beside a map, and 'within' needs its band.
  const std::string reversed = error_of("b1.yaml", head + params + "    holds_if: {within: [1.25, 0.8]}\n    required: true\n", t);
  CHECK(reversed.find("b1.yaml:6") != std::string::npos);
  CHECK(reversed.find("holds_if.within") != std::string::npos);
  CHECK(reversed.find("low < high") != std::string::npos);
  const std::string short_band = error_of("b2.yaml", head + params + "    holds_if: {within: [0.8]}\n    required: true\n", t);
  CHECK(short_band.find("holds_if.within") != std::string::npos);
  const std::string two = error_of("b3.yaml", head + params + "    holds_if: {above: 0, below: 2}\n    required: true\n", t);
  CHECK(two.find("b3.yaml:6") != std::string::npos);
  CHECK(two.find("exactly one of at_least, above, at_most, below, within") != std::string::npos);
  const std::string both = error_of("b4.yaml", head + params + "    threshold: 1\n    holds_if: {above: 0}\n    required: true\n", t);
  CHECK(both.find("b4.yaml:6") != std::string::npos);
  CHECK(both.find("remove threshold") != std::string::npos);
  const std::string scalar_band = error_of("b5.yaml", head + params + "    threshold: 1\n    holds_if: within\n    required: true\n", t);
  CHECK(scalar_band.find("b5.yaml:7") != std::string::npos);
  CHECK(scalar_band.find("{within: [low, high]}") != std::string::npos);
  const std::string aspect = error_of("b6.yaml", head + "    aspect: size\n" + params + tail, t);
  CHECK(aspect.find("b6.yaml:4") != std::string::npos);
  CHECK(aspect.find("aspect") != std::string::npos);
  const std::string rule = error_of("z.yaml", "zero_rule: nearest\n" + head + params + tail, t);
  CHECK(rule.find("z.yaml:1") != std::string::npos);
  CHECK(rule.find("zero_rule") != std::string::npos);
  const std::string tables = error_of("p.yaml", "paper_tables: absent.yaml\n" + head + params + tail, t);
  CHECK(tables.find("p.yaml:1") != std::string::npos);
  CHECK(tables.find("absent.yaml") != std::string::npos);
}

TEST_CASE("claims: a paper tables file's errors name the file, line and key", "[claims][paper][input]") {
  const std::string shipped = read_file(kSource / "configs/claims/paper_tables.yaml");
  auto error = [&](const std::string& name, const std::string& from, const std::string& to) -> std::string {
    std::string text = shipped;
    REQUIRE(text.find(from) != std::string::npos);
    text.replace(text.find(from), from.size(), to);
    try {
      load_paper_tables(write_temp(name, text));
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  // Table 1's env1 row (line 26) one number short, and its env4 row left out.
  const std::string short_row =
      error("short.yaml", "env1: [1.00, 1.22, 3.59, 5.69]", "env1: [1.00, 1.22, 3.59]");
  CHECK(short_row.find("short.yaml:26:") != std::string::npos);
  CHECK(short_row.find("field 'table1.rows.env1': expected 4 numbers (one per method), got 3") != std::string::npos);
  const std::string no_row = error("missing.yaml", "    env4: [1.04, 1.00, 4.26, 4.85]\n  total_sum", "  total_sum");
  CHECK(no_row.find("field 'table1.rows': has no row env4 (one per environment)") != std::string::npos);
  const std::string unknown = error("label.yaml", "table1:\n  true_cost: P", "table1:\n  true_cost: Q");
  CHECK(unknown.find("field 'table1.true_cost': 'Q' is not one of the true_costs labels (P, O, V)") != std::string::npos);
  const std::string precision = error("precision.yaml", "printed_precision: 0.01", "printed_precision: 0");
  CHECK(precision.find("field 'printed_precision': must be > 0, got 0") != std::string::npos);
}
