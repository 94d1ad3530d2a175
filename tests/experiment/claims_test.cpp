// Claims as code (claims.hpp, claim_kinds.hpp, bootstrap.hpp): every claim kind on hand-made
// tables, the shipped configs/claims/paper.yaml on the paper's own printed tables, the bootstrap's
// determinism and sanity, and the located errors of a claims file.
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "source_dir.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/random.hpp"
#include "formbench/experiment/bootstrap.hpp"
#include "formbench/experiment/claims.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

/// An "all" run of `method` in `env` with the given means.
RunOutcome run(const std::string& env, const std::string& method, int trial,
               const std::map<std::string, double>& means) {
  RunOutcome r;
  r.id = env + "__" + method + "__all__t" + std::to_string(trial);
  r.environment = env;
  r.method = method;
  r.true_cost = kAllTrueCosts;
  r.trial = trial;
  r.ok = true;
  r.means = means;
  return r;
}

/// The paper's printed relative costs as one-trial means (each row's best is 1.00, so the
/// relative costs come out as printed). Table 2's Env 3 protection row repeats Env 2's by a
/// typo; its Total Sum row (46.36 for FS, 40.23 for AF) adds Table 1's Env 3 row, used here.
Tables paper_tables() {
  const std::vector<std::string> methods = {"FP-AW", "FP", "FS", "AF"};
  // env -> cost -> values per method (FP-AW, FP, FS, AF)
  const std::map<std::string, std::map<std::string, std::vector<double>>> printed = {
      {"env1", {{"protection", {1.00, 1.22, 3.59, 5.69}}, {"obstacle", {1.00, 16.65, 6.20, 1.41}},
                {"violation", {1.00, 1.12, 1.24, 1.24}}}},
      {"env2", {{"protection", {1.80, 1.00, 4.21, 11.40}}, {"obstacle", {3.73, 14.52, 4.73, 1.00}},
                {"violation", {1.07, 1.00, 1.17, 2.03}}}},
      {"env3", {{"protection", {1.18, 1.00, 3.12, 7.76}}, {"obstacle", {2.29, 15.51, 2.59, 1.00}},
                {"violation", {1.30, 1.00, 1.01, 1.52}}}},
      {"env4", {{"protection", {1.04, 1.00, 4.26, 4.85}}, {"obstacle", {10.59, 27.21, 12.75, 1.00}},
                {"violation", {1.00, 1.75, 1.49, 1.32}}}},
  };
  std::vector<RunOutcome> runs;
  for (const auto& [env, costs] : printed)
    for (std::size_t m = 0; m < methods.size(); ++m) {
      std::map<std::string, double> means;
      for (const auto& [cost, values] : costs) means[cost] = values[m];
      runs.push_back(run(env, methods[m], 0, means));
    }
  return build_tables({"protection", "obstacle", "violation"}, {"env1", "env2", "env3", "env4"}, methods, runs);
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
  p.true_cost = cost;
  p.environments = t.environments;
  p.methods = std::move(methods);
  p.others = std::move(others);
  return p;
}

/// Two environments, three methods; protection means chosen so the totals are easy by hand:
///   e1: A 1, B 2, C 4  -> relative 1, 2, 4;  ranks 1, 2, 3
///   e2: A 3, B 1, C 2  -> relative 3, 1, 2;  ranks 3, 1, 2
/// T: A 4, B 3, C 6.  R: A 2, B 1.5, C 2.5.
std::vector<RunOutcome> small_runs() {
  return {run("e1", "A", 0, {{"p", 1}}), run("e1", "B", 0, {{"p", 2}}), run("e1", "C", 0, {{"p", 4}}),
          run("e2", "A", 0, {{"p", 3}}), run("e2", "B", 0, {{"p", 1}}), run("e2", "C", 0, {{"p", 2}})};
}
Tables small_tables() { return build_tables({"p"}, {"e1", "e2"}, {"A", "B", "C"}, small_runs()); }
std::vector<CellTrials> small_trials() { return collect_cell_trials({"p"}, {"e1", "e2"}, {"A", "B", "C"}, small_runs()); }
}  // namespace

TEST_CASE("claims: the paper's own tables give the paper's values", "[claims]") {
  const Tables t = paper_tables();
  // The hand-made table reproduces the printed totals first.
  CHECK(*t.find("protection", "TOTAL", "FP-AW")->relative == Approx(5.02));
  CHECK(*t.find("protection", "TOTAL", "FP")->relative == Approx(4.22));
  CHECK(*t.find("ALL", "TOTAL", "FP-AW")->relative == Approx(27.00));
  CHECK(*t.find("ALL", "TOTAL", "FP")->relative == Approx(82.98));
  CHECK(*t.find("ALL", "TOTAL", "FS")->relative == Approx(46.36));
  CHECK(*t.find("ALL", "TOTAL", "AF")->relative == Approx(40.23).epsilon(1e-3));  // printed sum rounds

  // T2 over every environment is the ALL total of the tables bit for bit (same summation order).
  for (const std::string m : {"FP-AW", "FP", "FS", "AF"})
    CHECK(relative_total(t, m, scope(t, "ALL", {m}, {})) == *t.find("ALL", "TOTAL", m)->relative);

  const ClaimsFile file = load_claims_file(kSource / "configs/claims/paper.yaml", t);
  REQUIRE(file.claims.size() == 4);
  CHECK(file.bootstrap.resamples == 2000);
  CHECK(file.bootstrap.level == 0.95);
  const std::map<std::string, double> paper = {{"a", 0.77}, {"b", 0.33}, {"c", 1.79}, {"d", 1.19}};
  for (const Claim& c : file.claims) {
    INFO("claim " << c.id);
    CHECK(c.required);
    const double v = c.kind->value(t, c.parameters);
    CHECK(std::fabs(v - paper.at(c.id)) < 0.005);  // the paper prints two decimals
    CHECK(holds(c.holds_if, v, c.threshold));
  }
  // The second opinions on the paper's tables: planners rank better on protection (1.5 against
  // 3.5), FP-AW best overall (1.75), FP-AW and FP within half a rank on protection; but FP is not
  // worst by rank (2.42 against FS 2.96, AF 2.88): its Table 2 total comes from the obstacle cells'
  // large ratios (16.65, 14.52, 15.51, 27.21), exactly what the bounded metric discounts.
  for (const Claim& c : file.claims) {
    INFO("claim " << c.id << ": " << c.kind->rank_opinion(t, c.parameters).rule);
    CHECK(c.kind->rank_opinion(t, c.parameters).holds == (c.id != "c"));
  }
  const RankOpinion worst = file.claims[2].kind->rank_opinion(t, file.claims[2].parameters);
  CHECK(worst.mean_ranks.at("FP") == Approx(29.0 / 12));
  CHECK(worst.mean_ranks.at("FS") == Approx(35.5 / 12));
  // (d)'s ranks: FP-AW 1.75 (1, 2, 2, 2), FP 1.25 (2, 1, 1, 1): 0.5 apart, on the tolerance.
  const Claim& d = file.claims[3];
  const RankOpinion o = d.kind->rank_opinion(t, d.parameters);
  CHECK(o.mean_ranks.at("FP-AW") == Approx(1.75));
  CHECK(o.mean_ranks.at("FP") == Approx(1.25));
}

TEST_CASE("claims: mean ranks are bounded where the relative cost explodes", "[claims][tables]") {
  // A best mean near zero makes every other ratio huge; the ranks stay 1..3 with ties averaged.
  std::vector<RunOutcome> runs = {run("e", "A", 0, {{"v", 1e-9}}), run("e", "B", 0, {{"v", 0.5}}),
                                  run("e", "C", 0, {{"v", 0.5}})};
  const Tables t = build_tables({"v"}, {"e"}, {"A", "B", "C"}, runs);
  CHECK(*t.find("v", "e", "B")->relative == Approx(5e8));
  CHECK(*t.find("v", "e", "A")->rank == 1.0);
  CHECK(*t.find("v", "e", "B")->rank == 2.5);
  CHECK(*t.find("v", "e", "C")->rank == 2.5);
  CHECK(*t.find("v", "TOTAL", "C")->rank == 2.5);
  CHECK(*t.find("ALL", "TOTAL", "C")->mean_rank == 2.5);
}

TEST_CASE("claims: each kind's value and rank opinion on a hand-made table", "[claims]") {
  const Tables t = small_tables();
  SECTION("mean_reduction") {
    const ClaimKind* k = find_claim_kind("mean_reduction");
    REQUIRE(k);
    const ClaimParameters p = scope(t, "p", {"A", "B"}, {"C"});
    // ((1 - 4/6) + (1 - 3/6)) / 2
    CHECK(k->value(t, p) == Approx((1.0 / 3 + 0.5) / 2));
    const RankOpinion o = k->rank_opinion(t, p);
    CHECK(o.holds);  // (2 + 1.5) / 2 < 2.5
    CHECK(o.mean_ranks.at("C") == Approx(2.5));
    CHECK_FALSE(k->rank_opinion(t, scope(t, "p", {"C"}, {"A", "B"})).holds);
  }
  SECTION("lead_margin") {
    const ClaimKind* k = find_claim_kind("lead_margin");
    REQUIRE(k);
    CHECK(k->value(t, scope(t, "p", {"B"}, {"A", "C"})) == Approx(1 - 3.0 / 4));  // min(1/4, 1/2)
    CHECK(k->value(t, scope(t, "p", {"A"}, {"B", "C"})) == Approx(1 - 4.0 / 3));  // negative: B is lower
    CHECK(k->rank_opinion(t, scope(t, "p", {"B"}, {"A", "C"})).holds);
    CHECK_FALSE(k->rank_opinion(t, scope(t, "p", {"A"}, {"B", "C"})).holds);
  }
  SECTION("worst_ratio") {
    const ClaimKind* k = find_claim_kind("worst_ratio");
    REQUIRE(k);
    CHECK(k->value(t, scope(t, "p", {"C"}, {"A", "B"})) == Approx(6.0 / 4));
    CHECK(k->value(t, scope(t, "p", {"B"}, {"A", "C"})) == Approx(3.0 / 6));
    CHECK(k->rank_opinion(t, scope(t, "p", {"C"}, {"A", "B"})).holds);
    CHECK_FALSE(k->rank_opinion(t, scope(t, "p", {"A"}, {"B", "C"})).holds);
  }
  SECTION("ratio") {
    const ClaimKind* k = find_claim_kind("ratio");
    REQUIRE(k);
    ClaimParameters p = scope(t, "p", {"A"}, {"B"});
    CHECK(k->value(t, p) == Approx(4.0 / 3));
    p.rank_tolerance = 0.5;
    CHECK(k->rank_opinion(t, p).holds);  // |2 - 1.5| <= 0.5
    p.rank_tolerance = 0.25;
    CHECK_FALSE(k->rank_opinion(t, p).holds);
  }
  SECTION("environments restrict the sums") {
    ClaimParameters p = scope(t, "p", {"A"}, {"B"});
    p.environments = {"e2"};
    CHECK(relative_total(t, "A", p) == Approx(3.0));
    CHECK(mean_rank(t, "A", p) == Approx(3.0));
  }
}

TEST_CASE("claims: verdicts, required claims and claims.json", "[claims]") {
  const Tables t = small_tables();
  const fs::path file = write_temp("kinds.yaml", R"(
bootstrap: {resamples: 50, seed: 3, level: 0.9}
claims:
  - {id: lead, text: "B leads", kind: lead_margin, parameters: {true_cost: p, method: B},
     threshold: 0.2, holds_if: at_least, required: true}
  - {id: big-lead, text: "B leads by half", kind: lead_margin, parameters: {true_cost: ALL, method: B},
     threshold: 0.5, holds_if: at_least, required: false}
)");
  const ClaimsFile f = load_claims_file(file, t);
  const ClaimsReport ok = check_claims(f, t, small_trials());
  REQUIRE(ok.results.size() == 2);
  CHECK(ok.results[0].holds);         // 0.25 >= 0.2
  CHECK_FALSE(ok.results[1].holds);   // 0.25 < 0.5
  CHECK(ok.required_hold);            // the failing one is not required
  ClaimsFile strict = f;
  strict.claims[1].required = true;
  CHECK_FALSE(check_claims(strict, t, small_trials()).required_hold);
  // One trial per cell: every resample is the table itself, so the interval is the point.
  CHECK(ok.results[0].low == ok.results[0].value);
  CHECK(ok.results[0].high == ok.results[0].value);
  CHECK(ok.results[0].confident);
  const auto j = nlohmann::json::parse(claims_to_json(ok));
  CHECK(j["schema"] == "formbench.claims/1");
  CHECK(j["claims"][0]["verdict"] == "holds");
  CHECK(j["claims"][1]["verdict"] == "fails");
  CHECK(j["claims"][0]["parameters"]["others"] == nlohmann::json({"A", "C"}));
  CHECK(claims_to_text(ok).find("required claims holding: 1 of 1") != std::string::npos);
}

namespace {
/// Noisy trials: in each of 2 environments, A ~ 1 + U, B ~ 2 + U, C ~ 3 + U (U uniform [0, 1)).
std::pair<Tables, std::vector<CellTrials>> noisy(int trials, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<RunOutcome> runs;
  for (const std::string env : {"e1", "e2"})
    for (int k = 0; k < trials; ++k) {
      runs.push_back(run(env, "A", k, {{"p", 1 + rng.uniform01()}}));
      runs.push_back(run(env, "B", k, {{"p", 2 + rng.uniform01()}}));
      runs.push_back(run(env, "C", k, {{"p", 3 + rng.uniform01()}}));
    }
  const std::vector<std::string> costs = {"p"}, envs = {"e1", "e2"}, methods = {"A", "B", "C"};
  return {build_tables(costs, envs, methods, runs), collect_cell_trials(costs, envs, methods, runs)};
}

ClaimsFile one_claim(int resamples, std::uint64_t seed, const Tables& t) {
  ClaimsFile f;
  f.bootstrap = {resamples, seed, 0.95};
  Claim c;
  c.id = "x";
  c.kind = find_claim_kind("lead_margin");
  c.parameters = scope(t, "p", {"A"}, {"B", "C"});
  c.threshold = 0.2;
  c.holds_if = HoldsIf::kAtLeast;
  c.required = true;
  f.claims.push_back(c);
  return f;
}
}  // namespace

TEST_CASE("claims: the bootstrap is deterministic for a seed and narrows with more trials", "[claims][bootstrap]") {
  const auto [t, trials] = noisy(5, 11);
  const ClaimsReport a = check_claims(one_claim(400, 7, t), t, trials);
  const ClaimsReport b = check_claims(one_claim(400, 7, t), t, trials);
  CHECK(a.results[0].low == b.results[0].low);
  CHECK(a.results[0].high == b.results[0].high);
  CHECK(claims_to_json(a) == claims_to_json(b));
  const ClaimsReport other = check_claims(one_claim(400, 8, t), t, trials);
  CHECK(other.results[0].low != a.results[0].low);
  // A resample depends on its index and the seed only, not on which were drawn before it.
  CHECK(tables_to_csv(bootstrap_resample(t, trials, 7, 123)) ==
        tables_to_csv((bootstrap_resample(t, trials, 7, 5), bootstrap_resample(t, trials, 7, 123))));
  CHECK(tables_to_csv(bootstrap_resample(t, trials, 7, 1)) != tables_to_csv(bootstrap_resample(t, trials, 7, 2)));

  // Sanity: the interval holds the point estimate, and is narrower with ten times the trials.
  const ClaimResult& r5 = a.results[0];
  CHECK(r5.low <= r5.value);
  CHECK(r5.value <= r5.high);
  CHECK(r5.low < r5.high);
  CHECK(r5.holds);      // A's total is about 3 against B's about 5: margin about 0.4
  CHECK(r5.confident);
  const auto [t50, trials50] = noisy(50, 12);
  const ClaimResult r50 = check_claims(one_claim(400, 7, t50), t50, trials50).results[0];
  CHECK(r50.low <= r50.value);
  CHECK(r50.value <= r50.high);
  CHECK(r50.high - r50.low < 0.6 * (r5.high - r5.low));
  // With a threshold inside the interval the verdict is not confident.
  ClaimsFile edge = one_claim(400, 7, t);
  edge.claims[0].threshold = (r5.low + r5.high) / 2;
  CHECK_FALSE(check_claims(edge, t, trials).results[0].confident);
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

TEST_CASE("claims: a claims file's errors name the file, line and field", "[claims][input]") {
  const Tables t = small_tables();
  auto error_of = [&](const std::string& name, const std::string& yaml) -> std::string {
    try {
      load_claims_file(write_temp(name, yaml), t);
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string head = "claims:\n  - id: x\n    text: t\n";
  const std::string tail = "    threshold: 1\n    holds_if: at_least\n    required: true\n";
  const std::string unknown_method =
      error_of("m.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: Z}\n" + tail);
  CHECK(unknown_method.find("m.yaml:5") != std::string::npos);
  CHECK(unknown_method.find("reference") != std::string::npos);
  CHECK(unknown_method.find("'Z' is not a method of the result folder (methods: A, B, C)") != std::string::npos);
  const std::string unknown_cost =
      error_of("c.yaml", head + "    kind: ratio\n    parameters: {true_cost: q, method: A, reference: B}\n" + tail);
  CHECK(unknown_cost.find("c.yaml:5") != std::string::npos);
  CHECK(unknown_cost.find("'q' is not a true cost") != std::string::npos);
  const std::string unknown_env = error_of(
      "e.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, environments: [e9]}\n" + tail);
  CHECK(unknown_env.find("'e9' is not an environment") != std::string::npos);
  const std::string unknown_kind = error_of("k.yaml", head + "    kind: telepathy\n    parameters: {}\n" + tail);
  CHECK(unknown_kind.find("k.yaml:4") != std::string::npos);
  CHECK(unknown_kind.find("kind") != std::string::npos);
  const std::string extra = error_of(
      "x.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B, colour: red}\n" + tail);
  CHECK(extra.find("colour") != std::string::npos);
  const std::string malformed = error_of("y.yaml", "claims: [\n  - {id: x\n");
  CHECK(malformed.find("y.yaml") != std::string::npos);
  const std::string twice = error_of(
      "t.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n" + tail +
                    "  - id: x\n    text: t\n    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n" + tail);
  CHECK(twice.find("given twice") != std::string::npos);
  const std::string bad_holds = error_of(
      "h.yaml", head + "    kind: ratio\n    parameters: {true_cost: p, method: A, reference: B}\n    threshold: 1\n"
                       "    holds_if: roughly\n    required: true\n");
  CHECK(bad_holds.find("h.yaml:7") != std::string::npos);
}
