#include <catch2/catch.hpp>

#include "formbench/experiment/compare.hpp"
#include "formbench/experiment/tables.hpp"
#include "test_records.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

using namespace formbench;

namespace {
RunRecord outcome(const std::string& env, const std::string& method, const std::string& cost, int trial,
                   double p, double o, bool ok = true) {
  return test::run_record(env, method, cost, trial, {{"protection", p}, {"obstacle", o}}, ok);
}
/// formbench.tables/1's zero rule: these tests were written for it.
const RelativeRule kOld = RelativeRule::lowest_positive();
}  // namespace

TEST_CASE("tables: means, std, relative costs and totals", "[tables]") {
  std::vector<RunRecord> runs = {
      // A observes each cost (one run per cost), B is scored on every cost from one run.
      outcome("e1", "A", "protection", 0, 0.2, 99), outcome("e1", "A", "protection", 1, 0.4, 99),
      outcome("e1", "A", "obstacle", 0, 99, 3.0),   outcome("e1", "A", "obstacle", 1, 99, 5.0),
      outcome("e1", "B", "all", 0, 0.6, 2.0),       outcome("e1", "B", "all", 1, 0.6, 2.0),
      outcome("e2", "A", "protection", 0, 0.0, 0),  outcome("e2", "A", "obstacle", 0, 0, 1.0),
      outcome("e2", "B", "all", 0, 0.5, 1.0),       outcome("e2", "B", "all", 1, 0, 0, false),
  };
  const Tables t = build_tables({"protection", "obstacle"}, {"e1", "e2"}, {"A", "B"}, runs, kOld);
  const TableCell* a = t.find("protection", "e1", "A");
  REQUIRE(a);
  CHECK(*a->mean == Approx(0.3));
  CHECK(*a->std == Approx(std::sqrt(0.02)));
  CHECK(*a->relative == Approx(1.0));
  CHECK(*t.find("protection", "e1", "B")->relative == Approx(2.0));
  CHECK(*t.find("obstacle", "e1", "A")->relative == Approx(2.0));  // 4 / 2
  CHECK(*t.find("obstacle", "e1", "B")->relative == Approx(1.0));
  // The old zero rule: a mean of 0 gets relative 0; the others divide by the lowest positive mean.
  CHECK(*t.find("protection", "e2", "A")->relative == Approx(0.0));
  CHECK(*t.find("protection", "e2", "B")->relative == Approx(1.0));
  // Failed trials are counted and kept out of the mean.
  CHECK(t.find("protection", "e2", "B")->failed == 1);
  CHECK(t.find("protection", "e2", "B")->trials == 1);
  CHECK(*t.find_total("protection", "B")->relative == Approx(3.0));
  CHECK(*t.find_total("obstacle", "A")->relative == Approx(3.0));
  CHECK(*t.find_overall("A")->relative == Approx(1.0 + 0.0 + 2.0 + 1.0));
  CHECK(*t.find_overall("B")->relative == Approx(2.0 + 1.0 + 1.0 + 1.0));
}

TEST_CASE("tables: all-zero means give relative 1, all-failed cells have none", "[tables]") {
  std::vector<RunRecord> runs = {outcome("e", "A", "all", 0, 0.0, 0.0), outcome("e", "B", "all", 0, 0.0, 0.0),
                                  outcome("e", "C", "all", 0, 0, 0, false)};
  const Tables t = build_tables({"protection"}, {"e"}, {"A", "B", "C"}, runs, kOld);
  CHECK(*t.find("protection", "e", "A")->relative == 1.0);
  CHECK(*t.find("protection", "e", "B")->relative == 1.0);
  CHECK_FALSE(t.find("protection", "e", "C")->relative.has_value());
  CHECK(*t.find_total("protection", "C")->relative == 0.0);
}

TEST_CASE("tables: CSV layout is fixed and round-trips", "[tables]") {
  std::vector<RunRecord> runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.5, 3.0)};
  const Tables t = build_tables({"protection", "obstacle"}, {"e1"}, {"A", "B"}, runs, kOld);
  const std::string csv = tables_to_csv(t);
  // The first version's 8 columns stay first and in order; rank, mean_rank and the safety
  // counters of the records (all 0 here) are appended.
  CHECK(csv.rfind("true_cost,environment,method,mean,std,relative,trials,failed,rank,mean_rank,safety_actuator,"
                  "safety_boundary,safety_collision,safety_obstacle_crossings\n", 0) == 0);
  CHECK(csv.find("protection,e1,B,0.5,0,2,1,0,2,2,0,0,0,0\n") != std::string::npos);
  CHECK(csv.find("protection,TOTAL,A,,,1,1,0,1,1,0,0,0,0\n") != std::string::npos);
  CHECK(csv.find("ALL,TOTAL,B,,,4,2,0,4,2,0,0,0,0\n") != std::string::npos);
  const Tables back = tables_from_csv(csv);
  CHECK(tables_to_csv(back) == csv);
  CHECK(compare_tables(back, t, 0.0).empty());
  CHECK_THROWS(tables_from_csv("a,b\n"));
  CHECK_THROWS(tables_from_csv("true_cost,environment,method,mean,std,relative,trials,failed,colour\n"));
  // A file of the first version (8 columns) still reads, for compare against old baselines.
  const Tables old = tables_from_csv("true_cost,environment,method,mean,std,relative,trials,failed\n"
                                     "protection,e1,A,0.25,0,1,1,0\nprotection,e1,B,0.5,0,2,1,0\n"
                                     "protection,TOTAL,A,,,1,1,0\nprotection,TOTAL,B,,,2,1,0\n");
  CHECK(*old.find("protection", "e1", "B")->relative == 2.0);
  CHECK_FALSE(old.find("protection", "e1", "B")->rank.has_value());
}

TEST_CASE("tables: find_at gives the cell find gives, built or parsed", "[tables]") {
  // Built tables skip the name check (cells_in_order); a parsed file with a missing cell does not.
  std::vector<RunRecord> runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.5, 3.0),
                                 outcome("e2", "A", "all", 0, 0.1, 2.5), outcome("e2", "B", "all", 0, 0.7, 0.5)};
  const Tables built = build_tables({"protection", "obstacle"}, {"e1", "e2"}, {"A", "B"}, runs, kOld);
  CHECK(built.cells_in_order);
  std::string csv = tables_to_csv(built);
  const std::string dropped = "obstacle,e1,A,";
  const std::size_t at = csv.find("\n" + dropped);
  REQUIRE(at != std::string::npos);
  csv.erase(at + 1, csv.find('\n', at + 1) - at);
  const Tables parsed = tables_from_csv(csv);
  CHECK_FALSE(parsed.cells_in_order);
  for (const Tables* t : {&built, &parsed})
    for (std::size_t c = 0; c < 2; ++c)
      for (std::size_t e = 0; e < 2; ++e)
        for (std::size_t m = 0; m < 2; ++m) {
          INFO(c << " " << e << " " << m << (t == &built ? " built" : " parsed"));
          CHECK(t->find_at(c, e, m) == t->find(t->true_costs[c], t->environments[e], t->methods[m]));
        }
  CHECK(parsed.find_at(1, 0, 0) == nullptr);  // the dropped cell
  CHECK(built.find_at(2, 0, 0) == nullptr);   // out of range
}

TEST_CASE("tables: safety counters are means over the runs that score each row", "[tables][safety]") {
  // A observes each cost (its own runs per cost), B is one "all" run per trial.
  auto with_safety = [](RunRecord r, long collision, long boundary) {
    r.safety.collision = collision;
    r.safety.boundary = boundary;
    return r;
  };
  std::vector<RunRecord> runs = {
      with_safety(outcome("e1", "A", "protection", 0, 0.2, 9), 10, 0),
      with_safety(outcome("e1", "A", "protection", 1, 0.4, 9), 30, 2),
      with_safety(outcome("e1", "A", "obstacle", 0, 9, 3.0), 100, 0),
      with_safety(outcome("e1", "B", "all", 0, 0.6, 2.0), 1, 0),
      with_safety(outcome("e1", "B", "all", 1, 0.6, 2.0), 3, 0),
      outcome("e1", "B", "all", 2, 0, 0, false),  // failed: no counters, not in the means
  };
  const Tables t = build_tables({"protection", "obstacle"}, {"e1"}, {"A", "B"}, runs, kOld);
  CHECK(t.safety_counters == std::vector<std::string>{"actuator", "boundary", "collision", "obstacle_crossings"});
  CHECK(t.find("protection", "e1", "A")->safety.at("collision") == Approx(20));
  CHECK(t.find("protection", "e1", "A")->safety.at("boundary") == Approx(1));
  CHECK(t.find("obstacle", "e1", "A")->safety.at("collision") == Approx(100));
  CHECK(t.find("protection", "e1", "B")->safety.at("collision") == Approx(2));
  CHECK(t.find("obstacle", "e1", "B")->safety.at("collision") == Approx(2));
  // ALL: every distinct run once (A: 10, 30, 100; B: 1, 3).
  CHECK(t.find_overall("A")->safety.at("collision") == Approx(140.0 / 3));
  CHECK(t.find_overall("B")->safety.at("collision") == Approx(2));
  const std::string csv = tables_to_csv(t);
  CHECK(csv.rfind("true_cost,environment,method,mean,std,relative,trials,failed,rank,mean_rank,safety_actuator,"
                  "safety_boundary,safety_collision,safety_obstacle_crossings\n", 0) == 0);
  CHECK(tables_to_csv(tables_from_csv(csv)) == csv);
  const std::string md = tables_to_markdown(t);
  CHECK(md.find("### Safety") != std::string::npos);
  CHECK(md.find("#### collision") != std::string::npos);
  CHECK(md.find("| e1 | protection | 20.0 | 2.0 |") != std::string::npos);
  CHECK(md.find("### Mean rank") != std::string::npos);
  const auto j = nlohmann::json::parse(tables_to_json(t));
  CHECK(j["tables"]["protection"]["environments"]["e1"]["A"]["safety"]["collision"] == 20.0);
  CHECK(j["tables"]["protection"]["environments"]["e1"]["A"]["rank"] == 1.0);
}

TEST_CASE("compare reports moved, missing and failed cells", "[tables][compare]") {
  std::vector<RunRecord> base_runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.5, 3.0)};
  std::vector<RunRecord> cur_runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.52, 3.0)};
  const Tables base = build_tables({"protection"}, {"e1"}, {"A", "B"}, base_runs, kOld);
  const Tables cur = build_tables({"protection"}, {"e1"}, {"A", "B"}, cur_runs, kOld);
  CHECK(compare_tables(cur, base, 0.05).empty());  // 2.0 -> 2.08 is within 5% of max(1, 2)
  const auto drifts = compare_tables(cur, base, 0.01);
  REQUIRE(drifts.size() >= 2);  // the cell and its totals
  CHECK(drifts[0].method == "B");
  const Tables other = build_tables({"protection"}, {"e1"}, {"A"}, {outcome("e1", "A", "all", 0, 0.25, 1.5)}, kOld);
  bool missing = false;
  for (const auto& d : compare_tables(other, base, 0.05)) missing |= d.what == "missing in current";
  CHECK(missing);
}

TEST_CASE("tables: the paper's zero rule gives the best method 1 and cannot explode", "[tables][zero]") {
  // Violation-like means of 300-step trials: one event per trial is 1/300 per step. FS has none,
  // FP-AW 0.0008 per step (less than one event per trial), AF 0.14.
  const RelativeRule rule = RelativeRule::resolution_of_steps(300);
  CHECK(rule.floor == 1.0 / 300);
  auto row = [](double a, double b, double c) {
    return std::vector<RunRecord>{outcome("e", "FP-AW", "all", 0, a, 1), outcome("e", "FS", "all", 0, b, 1),
                                   outcome("e", "AF", "all", 0, c, 1)};
  };
  const std::vector<std::string> methods = {"FP-AW", "FS", "AF"};
  const Tables t = build_tables({"protection"}, {"e"}, methods, row(0.0008, 0.0, 0.14), rule);
  // The best mean is 0: it gets exactly 1, a mean below the floor is told apart from neither, and
  // the worst ratio is its events per trial: 0.14 x 300 = 42.
  CHECK(*t.find("protection", "e", "FS")->relative == 1.0);
  CHECK(*t.find("protection", "e", "FP-AW")->relative == 1.0);
  CHECK(*t.find("protection", "e", "AF")->relative == Approx(42.0));
  // formbench.tables/1's rule on the same row: 0 for the best, the others over 0.0008 (175x).
  const Tables old = build_tables({"protection"}, {"e"}, methods, row(0.0008, 0.0, 0.14), kOld);
  CHECK(*old.find("protection", "e", "FS")->relative == 0.0);
  CHECK(*old.find("protection", "e", "AF")->relative == Approx(175.0));
  // A best mean ever nearer 0 leaves the new ratio bounded by largest mean / floor; the old one
  // grows without bound.
  for (double best : {1e-3, 1e-6, 1e-12, 0.0}) {
    INFO("best mean " << best);
    const Tables n = build_tables({"protection"}, {"e"}, methods, row(best, 0.05, 0.14), rule);
    CHECK(*n.find("protection", "e", "FP-AW")->relative == 1.0);
    CHECK(*n.find("protection", "e", "AF")->relative <= 0.14 * 300 + 1e-9);
    CHECK(std::isfinite(*n.find("protection", "e", "AF")->relative));
  }
  CHECK(*build_tables({"protection"}, {"e"}, methods, row(1e-12, 0.05, 0.14), kOld).find("protection", "e", "AF")->relative ==
        Approx(1.4e11));
  // Above the floor the rule is the paper's: mean / best mean, the best exactly 1.
  const Tables plain = build_tables({"protection"}, {"e"}, methods, row(0.3, 0.6, 0.9), rule);
  CHECK(*plain.find("protection", "e", "FP-AW")->relative == 1.0);
  CHECK(*plain.find("protection", "e", "FS")->relative == 0.6 / 0.3);
  // Every mean 0: every method is the best.
  const Tables zero = build_tables({"protection"}, {"e"}, methods, row(0, 0, 0), rule);
  for (const std::string& m : methods) CHECK(*zero.find("protection", "e", m)->relative == 1.0);
  // The rule needs a positive floor, and is recorded in tables.json, which reads back.
  CHECK_THROWS(RelativeRule::resolution(0.0, "none"));
  CHECK_THROWS(RelativeRule::resolution_of_steps(0));
  const auto j = nlohmann::json::parse(tables_to_json(t));
  CHECK(j["schema"] == "formbench.tables/2");
  CHECK(j["zero_rule"]["name"] == "resolution_floor");
  CHECK(j["zero_rule"]["floor"] == Approx(1.0 / 300));
  CHECK(j["zero_rule"]["basis"] == "one event per trial: 1 / 300 steps");
  CHECK(j["relative_rule"].get<std::string>().find("max(mean, f) / max(best mean, f)") != std::string::npos);
  const Tables back = tables_from_json(j);
  CHECK(back.relative_rule.zero_rule == ZeroRule::kResolutionFloor);
  CHECK(back.relative_rule.floor == rule.floor);
  CHECK(tables_to_csv(back) == tables_to_csv(t));
  const auto j_old = nlohmann::json::parse(tables_to_json(old));
  CHECK(j_old["zero_rule"]["name"] == "lowest_positive");
  CHECK(j_old["zero_rule"]["floor"].is_null());  // kOld knows no resolution
  // The folder's rule under lowest_positive still records the resolution, to be rebuilt under either.
  const Tables kept = build_tables({"protection"}, {"e"}, methods, row(0.0008, 0.0, 0.14),
                                   RelativeRule::lowest_positive(rule.floor, rule.basis));
  CHECK(nlohmann::json::parse(tables_to_json(kept))["zero_rule"]["floor"] == Approx(1.0 / 300));
  CHECK(*kept.find("protection", "e", "FS")->relative == 0.0);
  CHECK(tables_from_json(j_old).relative_rule.zero_rule == ZeroRule::kLowestPositive);
  CHECK(tables_to_markdown(t).find("Relative cost: relative = max(mean, f)") != std::string::npos);
  CHECK_THROWS(tables_from_json(nlohmann::json{{"schema", "formbench.tables/9"}}));
}
