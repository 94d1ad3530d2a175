#include <catch2/catch.hpp>

#include "formbench/experiment/compare.hpp"
#include "formbench/experiment/tables.hpp"

#include <nlohmann/json.hpp>

using namespace formbench;

namespace {
RunOutcome outcome(const std::string& env, const std::string& method, const std::string& cost, int trial,
                   double p, double o, bool ok = true) {
  RunOutcome r;
  r.id = env + "__" + method + "__" + cost + "__t" + std::to_string(trial);
  r.environment = env;
  r.method = method;
  r.true_cost = cost;
  r.trial = trial;
  r.ok = ok;
  if (ok) r.means = {{"protection", p}, {"obstacle", o}};
  return r;
}
}  // namespace

TEST_CASE("tables: means, std, relative costs and totals", "[tables]") {
  std::vector<RunOutcome> runs = {
      // A observes each cost (one run per cost), B is scored on every cost from one run.
      outcome("e1", "A", "protection", 0, 0.2, 99), outcome("e1", "A", "protection", 1, 0.4, 99),
      outcome("e1", "A", "obstacle", 0, 99, 3.0),   outcome("e1", "A", "obstacle", 1, 99, 5.0),
      outcome("e1", "B", "all", 0, 0.6, 2.0),       outcome("e1", "B", "all", 1, 0.6, 2.0),
      outcome("e2", "A", "protection", 0, 0.0, 0),  outcome("e2", "A", "obstacle", 0, 0, 1.0),
      outcome("e2", "B", "all", 0, 0.5, 1.0),       outcome("e2", "B", "all", 1, 0, 0, false),
  };
  const Tables t = build_tables({"protection", "obstacle"}, {"e1", "e2"}, {"A", "B"}, runs);
  const TableCell* a = t.find("protection", "e1", "A");
  REQUIRE(a);
  CHECK(*a->mean == Approx(0.3));
  CHECK(*a->std == Approx(std::sqrt(0.02)));
  CHECK(*a->relative == Approx(1.0));
  CHECK(*t.find("protection", "e1", "B")->relative == Approx(2.0));
  CHECK(*t.find("obstacle", "e1", "A")->relative == Approx(2.0));  // 4 / 2
  CHECK(*t.find("obstacle", "e1", "B")->relative == Approx(1.0));
  // Zero rule: a mean of 0 gets relative 0; the others divide by the lowest positive mean.
  CHECK(*t.find("protection", "e2", "A")->relative == Approx(0.0));
  CHECK(*t.find("protection", "e2", "B")->relative == Approx(1.0));
  // Failed trials are counted and kept out of the mean.
  CHECK(t.find("protection", "e2", "B")->failed == 1);
  CHECK(t.find("protection", "e2", "B")->trials == 1);
  CHECK(*t.find("protection", "TOTAL", "B")->relative == Approx(3.0));
  CHECK(*t.find("obstacle", "TOTAL", "A")->relative == Approx(3.0));
  CHECK(*t.find("ALL", "TOTAL", "A")->relative == Approx(1.0 + 0.0 + 2.0 + 1.0));
  CHECK(*t.find("ALL", "TOTAL", "B")->relative == Approx(2.0 + 1.0 + 1.0 + 1.0));
}

TEST_CASE("tables: all-zero means give relative 1, all-failed cells have none", "[tables]") {
  std::vector<RunOutcome> runs = {outcome("e", "A", "all", 0, 0.0, 0.0), outcome("e", "B", "all", 0, 0.0, 0.0),
                                  outcome("e", "C", "all", 0, 0, 0, false)};
  const Tables t = build_tables({"protection"}, {"e"}, {"A", "B", "C"}, runs);
  CHECK(*t.find("protection", "e", "A")->relative == 1.0);
  CHECK(*t.find("protection", "e", "B")->relative == 1.0);
  CHECK_FALSE(t.find("protection", "e", "C")->relative.has_value());
  CHECK(*t.find("protection", "TOTAL", "C")->relative == 0.0);
}

TEST_CASE("tables: CSV layout is fixed and round-trips", "[tables]") {
  std::vector<RunOutcome> runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.5, 3.0)};
  const Tables t = build_tables({"protection", "obstacle"}, {"e1"}, {"A", "B"}, runs);
  const std::string csv = tables_to_csv(t);
  // The first version's 8 columns stay first and in order; rank and mean_rank are appended.
  CHECK(csv.rfind("true_cost,environment,method,mean,std,relative,trials,failed,rank,mean_rank\n", 0) == 0);
  CHECK(csv.find("protection,e1,B,0.5,0,2,1,0,2,2\n") != std::string::npos);
  CHECK(csv.find("protection,TOTAL,A,,,1,1,0,1,1\n") != std::string::npos);
  CHECK(csv.find("ALL,TOTAL,B,,,4,2,0,4,2\n") != std::string::npos);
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

TEST_CASE("tables: safety counters are means over the runs that score each row", "[tables][safety]") {
  // A observes each cost (its own runs per cost), B is one "all" run per trial.
  auto with_safety = [](RunOutcome r, double collision, double boundary) {
    r.safety = {{"collision", collision}, {"boundary", boundary}};
    return r;
  };
  std::vector<RunOutcome> runs = {
      with_safety(outcome("e1", "A", "protection", 0, 0.2, 9), 10, 0),
      with_safety(outcome("e1", "A", "protection", 1, 0.4, 9), 30, 2),
      with_safety(outcome("e1", "A", "obstacle", 0, 9, 3.0), 100, 0),
      with_safety(outcome("e1", "B", "all", 0, 0.6, 2.0), 1, 0),
      with_safety(outcome("e1", "B", "all", 1, 0.6, 2.0), 3, 0),
      outcome("e1", "B", "all", 2, 0, 0, false),  // failed: no counters, not in the means
  };
  const Tables t = build_tables({"protection", "obstacle"}, {"e1"}, {"A", "B"}, runs);
  CHECK(t.safety_counters == std::vector<std::string>{"boundary", "collision"});
  CHECK(t.find("protection", "e1", "A")->safety.at("collision") == Approx(20));
  CHECK(t.find("protection", "e1", "A")->safety.at("boundary") == Approx(1));
  CHECK(t.find("obstacle", "e1", "A")->safety.at("collision") == Approx(100));
  CHECK(t.find("protection", "e1", "B")->safety.at("collision") == Approx(2));
  CHECK(t.find("obstacle", "e1", "B")->safety.at("collision") == Approx(2));
  // ALL: every distinct run once (A: 10, 30, 100; B: 1, 3).
  CHECK(t.find("ALL", "TOTAL", "A")->safety.at("collision") == Approx(140.0 / 3));
  CHECK(t.find("ALL", "TOTAL", "B")->safety.at("collision") == Approx(2));
  const std::string csv = tables_to_csv(t);
  CHECK(csv.rfind("true_cost,environment,method,mean,std,relative,trials,failed,rank,mean_rank,safety_boundary,"
                  "safety_collision\n", 0) == 0);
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
  std::vector<RunOutcome> base_runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.5, 3.0)};
  std::vector<RunOutcome> cur_runs = {outcome("e1", "A", "all", 0, 0.25, 1.5), outcome("e1", "B", "all", 0, 0.52, 3.0)};
  const Tables base = build_tables({"protection"}, {"e1"}, {"A", "B"}, base_runs);
  const Tables cur = build_tables({"protection"}, {"e1"}, {"A", "B"}, cur_runs);
  CHECK(compare_tables(cur, base, 0.05).empty());  // 2.0 -> 2.08 is within 5% of max(1, 2)
  const auto drifts = compare_tables(cur, base, 0.01);
  REQUIRE(drifts.size() >= 2);  // the cell and its totals
  CHECK(drifts[0].method == "B");
  const Tables other = build_tables({"protection"}, {"e1"}, {"A"}, {outcome("e1", "A", "all", 0, 0.25, 1.5)});
  bool missing = false;
  for (const auto& d : compare_tables(other, base, 0.05)) missing |= d.what == "missing in current";
  CHECK(missing);
}
