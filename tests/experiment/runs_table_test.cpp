// runs.csv (runs_table.hpp): one row per run, columns named after the records, RFC 4180 quoting.
#include <catch2/catch.hpp>

#include "formbench/experiment/runs_table.hpp"

using namespace formbench;

TEST_CASE("runs.csv: a row per run, mean and safety columns from the records, quoted reasons", "[runs-csv]") {
  RunRecord a;
  a.id = "e1__A__all__t0";
  a.environment = "e1";
  a.method = "A";
  a.true_cost = CostSelector::every();
  a.trial = 0;
  a.seed = 18446744073709551615ULL;  // a seed uses all 64 bits
  a.means = {{"violation", 0.1}, {"protection", 1.0 / 3}, {"protection_raw", -2.5}};
  a.safety.collision = 12;
  RunRecord b = a;
  b.id = "e1__B__violation__t1";
  b.method = "B";
  b.true_cost = CostSelector::one("violation");
  b.trial = 1;
  b.seed = 42;
  b.status = RunStatus::kFailed;
  b.reason = "planner: \"NaN\" in step 3, agent 2";
  b.means.clear();
  const std::string csv = runs_to_csv({"protection", "violation"}, {a, b}, {2.5, std::nullopt});
  // Table order of the true costs first, then any other mean, alphabetical; counters alphabetical.
  CHECK(csv.rfind("id,environment,method,true_cost,trial,seed,status,reason,mean_protection,mean_violation,"
                  "mean_protection_raw,safety_actuator,safety_boundary,safety_collision,safety_obstacle_crossings,"
                  "wall_s\n",
                  0) == 0);
  CHECK(csv.find("\ne1__A__all__t0,e1,A,all,0,18446744073709551615,ok,,0.33333333333333331,0.10000000000000001,"
                 "-2.5,0,0,12,0,2.5\n") != std::string::npos);
  CHECK(csv.find("\ne1__B__violation__t1,e1,B,violation,1,42,failed,\"planner: \"\"NaN\"\" in step 3, agent 2\",,,,,,,,\n") !=
        std::string::npos);
  CHECK(csv_field("plain") == "plain");
  CHECK(csv_field("two\nlines") == "\"two\nlines\"");
  CHECK(csv_field("a,b") == "\"a,b\"");
}
