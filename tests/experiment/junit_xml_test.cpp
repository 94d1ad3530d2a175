// The JUnit writer (junit.hpp) and the reports of compare and claims (junit_reports.hpp). That
// the documents are valid against tests/ci/junit.xsd and parse back to the same strings is
// checked on the real CLI's output by tests/ci/junit_cli_test.py.
#include <catch2/catch.hpp>
#include <cmath>

#include "formbench/experiment/junit_reports.hpp"

using namespace formbench;

namespace {

const std::string kFffd = "\xEF\xBF\xBD";  // U+FFFD, the replacement character

RunRecord scored_run(const std::string& method, double protection, bool ok = true) {
  RunRecord r;
  r.id = "e1__" + method + "__all__t0";
  r.environment = "e1";
  r.method = method;
  r.true_cost = CostSelector::every();
  r.status = ok ? RunStatus::kOk : RunStatus::kFailed;
  if (ok) r.means = {{"protection", protection}};
  return r;
}

// The relative costs below are mean / lowest mean: the rule that needs no resolution.
Tables protection_tables(const std::vector<RunRecord>& runs, const std::vector<std::string>& methods) {
  return build_tables({"protection"}, {"e1"}, methods, runs, RelativeRule::lowest_positive());
}

}  // namespace

TEST_CASE("junit: XML escaping of text and attributes", "[junit]") {
  CHECK(xml_escape_text("a<b & c>d \"q\" 'a'\tx\ny\rz") == "a&lt;b &amp; c&gt;d \"q\" 'a'\tx\ny&#13;z");
  CHECK(xml_escape_attribute("a<b & c>d \"q\" 'a'\tx\ny\rz") ==
        "a&lt;b &amp; c&gt;d &quot;q&quot; &apos;a&apos;&#9;x&#10;y&#13;z");
  CHECK(xml_escape_text("]]>") == "]]&gt;");
  // UTF-8 that XML carries stays as it is: 2, 3 and 4 byte sequences, U+FFFD itself.
  const std::string utf8 = "\xC3\xA9 \xE2\x82\xAC \xF0\x9D\x84\x9E " + kFffd;  // é € 𝄞 U+FFFD
  CHECK(xml_escape_text(utf8) == utf8);
  CHECK(xml_escape_attribute(utf8) == utf8);
  // Characters XML 1.0 cannot carry, even as references, become U+FFFD.
  CHECK(xml_escape_text(std::string("a\0b", 3)) == "a" + kFffd + "b");
  CHECK(xml_escape_attribute("\x01\x08\x0B\x0C\x1F") == kFffd + kFffd + kFffd + kFffd + kFffd);
  CHECK(xml_escape_text("\xEF\xBF\xBE|\xEF\xBF\xBF") == kFffd + "|" + kFffd);  // U+FFFE, U+FFFF
  // Bytes that are not UTF-8: each bad byte one U+FFFD, the text after it kept.
  CHECK(xml_escape_text("a\xC3") == "a" + kFffd);                     // truncated
  CHECK(xml_escape_text("\x80x") == kFffd + "x");                     // stray continuation byte
  CHECK(xml_escape_text("\xC0\xAF") == kFffd + kFffd);                // overlong '/'
  CHECK(xml_escape_text("\xED\xA0\x80") == kFffd + kFffd + kFffd);    // a surrogate, U+D800
  CHECK(xml_escape_text("\xF4\x90\x80\x80") == kFffd + kFffd + kFffd + kFffd);  // past U+10FFFF
  CHECK(xml_escape_text("\xE2\x82<") == kFffd + kFffd + "&lt;");      // cut short by an ASCII byte
}

TEST_CASE("junit: the document of a suite", "[junit]") {
  JUnitSuite suite{"demo & co", {}};
  suite.cases.push_back({"k.x", "passes", std::nullopt});
  suite.cases.push_back({"k.x", "fails \"here\"", JUnitFailure{"value 2 > 1", "moved", "line 1\nline <2>\n"}});
  CHECK(suite.failures() == 1);
  CHECK(junit_to_xml(suite) ==
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<testsuites name=\"demo &amp; co\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\">\n"
        "  <testsuite name=\"demo &amp; co\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"0\">\n"
        "    <testcase classname=\"k.x\" name=\"passes\"/>\n"
        "    <testcase classname=\"k.x\" name=\"fails &quot;here&quot;\">\n"
        "      <failure message=\"value 2 &gt; 1\" type=\"moved\">line 1\nline &lt;2&gt;\n</failure>\n"
        "    </testcase>\n"
        "  </testsuite>\n"
        "</testsuites>\n");
  const JUnitSuite empty{"none", {}};
  CHECK(junit_to_xml(empty).find("tests=\"0\" failures=\"0\"") != std::string::npos);
}

TEST_CASE("junit: compare gives one case per row, a failure for each row that moved", "[junit][compare]") {
  const Tables base = protection_tables({scored_run("A", 0.25), scored_run("B", 0.5)}, {"A", "B"});
  const Tables same = protection_tables({scored_run("A", 0.25), scored_run("B", 0.5)}, {"A", "B"});
  const Tables moved = protection_tables({scored_run("A", 0.25), scored_run("B", 0.75)}, {"A", "B"});
  const Tables fewer = protection_tables({scored_run("A", 0.25)}, {"A"});

  const TablesComparison equal = compare_cells(same, base, 0.05);
  // Cells e1 x {A, B}, TOTAL x {A, B}, ALL,TOTAL x {A, B}.
  REQUIRE(equal.cells.size() == 6);
  const JUnitSuite passing = comparison_to_junit(equal);
  REQUIRE(passing.cases.size() == 6);
  CHECK(passing.failures() == 0);
  CHECK(passing.cases[0].name == "protection,e1,A");
  CHECK(passing.cases[0].classname == "formbench.compare");
  CHECK(passing.cases[5].name == "ALL,TOTAL,B");

  // B: relative 2 -> 3. The cell, its TOTAL and the ALL row move; A's rows stay.
  const JUnitSuite failing = comparison_to_junit(compare_cells(moved, base, 0.05));
  REQUIRE(failing.cases.size() == 6);
  CHECK(failing.failures() == 3);
  CHECK_FALSE(failing.cases[0].failure);
  const JUnitCase& b = failing.cases[1];
  CHECK(b.name == "protection,e1,B");
  REQUIRE(b.failure);
  CHECK(b.failure->type == "moved");
  CHECK(b.failure->message ==
        "protection,e1,B: relative 2 -> 3 (+50.000000%) (relative cost: current 3, baseline 2; tolerance 0.05)");
  CHECK(b.failure->details.find("allowed: |current - baseline| <= 0.05 * max(1, |baseline|) = 0.1") !=
        std::string::npos);

  // A row only the baseline has, and one whose failed count changed.
  const TablesComparison missing = compare_cells(fewer, base, 0.05);
  const JUnitSuite missing_suite = comparison_to_junit(missing);
  bool found = false;
  for (const JUnitCase& c : missing_suite.cases)
    if (c.name == "protection,e1,B") {
      found = true;
      REQUIRE(c.failure);
      CHECK(c.failure->type == "missing");
      CHECK(c.failure->message.find("missing in current") != std::string::npos);
      CHECK(c.failure->message.find("current n/a, baseline 2") != std::string::npos);
      CHECK(c.failure->details.find("current: no such row") != std::string::npos);
    }
  CHECK(found);
  const Tables failed = protection_tables({scored_run("A", 0.25), scored_run("B", 0.5, false)}, {"A", "B"});
  const JUnitSuite failed_suite = comparison_to_junit(compare_cells(failed, base, 0.05));
  REQUIRE(failed_suite.cases[1].failure);
  CHECK(failed_suite.cases[1].failure->message.find("failed trials 0 -> 1") != std::string::npos);
}

TEST_CASE("junit: claims give one case per claim, a failure for each that fails", "[junit][claims]") {
  ClaimsReport report;
  report.bootstrap.level = 0.9;
  ClaimResult holds;
  holds.claim.id = "a";
  holds.claim.text = "A beats <B> & C";
  holds.holds = true;
  ClaimResult fails;
  fails.claim.id = "b";
  fails.claim.text = "B is on par";
  fails.claim.rule.threshold = 1.25;
  fails.claim.rule.kind = HoldsIf::kAtMost;
  fails.claim.required = true;
  fails.value = 1.5;
  fails.trials.available = true;
  fails.trials.interval.low = 1.375;
  fails.trials.interval.high = 1.625;
  fails.environments.available = true;
  fails.environments.interval.low = 1.25;
  fails.environments.interval.high = 1.75;
  fails.holds = false;
  ClaimResult optional = fails;
  optional.claim.id = "c";
  optional.claim.required = false;
  optional.value = std::nan("");
  report.results = {holds, fails, optional};

  const JUnitSuite suite = claims_to_junit(report);
  REQUIRE(suite.cases.size() == 3);
  CHECK(suite.failures() == 2);
  CHECK(suite.cases[0].name == "a: A beats <B> & C");
  CHECK(suite.cases[0].classname == "formbench.claims");
  CHECK_FALSE(suite.cases[0].failure);
  REQUIRE(suite.cases[1].failure);
  CHECK(suite.cases[1].failure->message ==
        "claim b fails: value 1.5, 90% trial-level interval [1.375, 1.625], 90% environment-level interval "
        "[1.25, 1.75], holds if <= 1.25 (required)");
  CHECK(suite.cases[1].failure->type == "required claim");
  REQUIRE(suite.cases[2].failure);
  CHECK(suite.cases[2].failure->message.rfind("claim c fails: value n/a,", 0) == 0);
  CHECK(suite.cases[2].failure->type == "claim not required");
  CHECK(junit_to_xml(suite).find("name=\"a: A beats &lt;B&gt; &amp; C\"") != std::string::npos);
}
