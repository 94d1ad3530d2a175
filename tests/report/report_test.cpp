// The report's parts (report.hpp, html.hpp, svg_plots.hpp, readings.hpp, trace_weights.hpp): text
// escaping, data: images, plot axes, the trace reader, the readings, and the page's input from
// results/paper: the paper's own claim values, the marks of a baseline, bad input. The page in a
// browser is tests/report/report_browser_test.py.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/value_range.hpp"
#include "formbench/report/html.hpp"
#include "formbench/report/readings.hpp"
#include "formbench/report/report.hpp"
#include "formbench/report/svg_plots.hpp"
#include "formbench/report/trace_weights.hpp"
#include "scratch_folder.hpp"
#include "source_dir.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace {

const fs::path kPaperFolder = kSource / "results/paper";
const fs::path kClaims = kSource / "configs/claims/paper.yaml";

/// A fresh copy of results/paper (records, tables, figures; no traces, no page).
fs::path paper_copy(const std::string& name) {
  const fs::path dir = scratch_folder("report", name);
  for (const char* part : {"manifest.json", "tables.csv", "tables.json", "tables.md", "runs.csv", "runs", "timing", "figures"})
    fs::copy(kPaperFolder / part, dir / part, fs::copy_options::recursive);
  return dir;
}

std::string replace_once(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("report: text, numbers and base64 for the page", "[report]") {
  CHECK(escape_html("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
  CHECK(fixed_text(2.656851) == "2.66");
  CHECK(fixed_text(-0.001) == "0.00");  // no sign that is not there
  CHECK(fixed_text(-0.75, 3) == "-0.750");
  CHECK(fixed_text(std::nullopt) == "n/a");
  CHECK(fixed_text(INFINITY) == "n/a");
  CHECK(sort_key(NAN).empty());
  CHECK(sort_key(0.1) == "0.1");
  // RFC 4648, section 10.
  const std::vector<std::pair<std::string, std::string>> vectors = {
      {"", ""}, {"f", "Zg=="}, {"fo", "Zm8="}, {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="}, {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : vectors) CHECK(base64(in) == out);
  CHECK(base64(std::string("\xff\xfe\x00", 3)) == "//4A");
}

TEST_CASE("report: PNG figures become data: URIs, other or damaged files are refused", "[report]") {
  const fs::path png = kPaperFolder / "figures/tables.png";
  const std::string bytes = read_file(png);
  const std::string uri = png_data_uri(bytes, png);
  CHECK(uri.rfind("data:image/png;base64,iVBORw0KGgo", 0) == 0);
  CHECK(uri.size() == std::string("data:image/png;base64,").size() + (bytes.size() + 2) / 3 * 4);
  CHECK_THROWS_WITH(png_data_uri("GIF89a....................", "x.png"), Catch::Contains("x.png") && Catch::Contains("not a PNG"));
  CHECK_THROWS_WITH(png_data_uri(bytes.substr(0, 1000), "cut.png"), Catch::Contains("cut.png") && Catch::Contains("cut short"));
  std::string no_header = bytes;
  no_header.replace(12, 4, "IDAT");
  CHECK_THROWS_WITH(png_data_uri(no_header, "h.png"), Catch::Contains("IHDR"));
}

TEST_CASE("report: plot axes and SVG", "[report]") {
  CHECK(axis_ticks(0, 1, 4) == std::vector<double>{0, 0.5, 1});
  CHECK(axis_ticks(-0.3, 2.2, 5) == std::vector<double>{0, 0.5, 1, 1.5, 2});
  const std::vector<double> small = axis_ticks(0.0301, 0.0349, 4);
  REQUIRE(small.size() >= 2);
  CHECK(small.front() >= 0.0301);
  CHECK(small.back() <= 0.0349);
  CHECK_THROWS(axis_ticks(1, 1, 4));
  CHECK_THROWS(axis_ticks(0, NAN, 4));

  const std::string svg = strip_plot_svg("env1: <protection>", "mean per step",
                                         {{"FP-AW", palette_colour(0), {0.1, 0.2, 0.15}, {"t0", "t1", "t2"}},
                                          {"FS", palette_colour(2), {}, {}}});
  CHECK(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
  const std::regex circle("<circle ");
  CHECK(std::distance(std::sregex_iterator(svg.begin(), svg.end(), circle), std::sregex_iterator()) == 3);
  CHECK(svg.find("env1: &lt;protection&gt;") != std::string::npos);
  CHECK(svg.find("<title>t1</title>") != std::string::npos);
  CHECK(svg.find(">none</text>") != std::string::npos);  // a group without values says so
  CHECK(svg.find("#2ca02c") == std::string::npos);       // and draws no mean
  const std::string lines = line_plot_svg("w", "time [s]", "weight", {{"protection", "#1f77b4", {0, 1, 2}, {0.2, 0.4, 0.3}}});
  CHECK(lines.find("<polyline") != std::string::npos);
  CHECK_THROWS(line_plot_svg("w", "t", "w", {{"bad", "#000", {0, 1}, {0.2}}}));
}

TEST_CASE("report: weights of a trace CSV, every stride-th step and the last", "[report]") {
  std::string csv = "step,time_s,w0,w1,surrogate\n";
  for (int k = 0; k < 10; ++k)
    csv += std::to_string(k) + "," + std::to_string(0.033 * k) + "," + std::to_string(0.1 * k) + ",0.5,1\n";
  const WeightTrace t = weights_from_trace_csv(csv, "t.csv", 4);
  CHECK(t.steps == 10);
  CHECK(t.stride == 3);
  REQUIRE(t.weights.size() == 2);
  CHECK(t.time_s.size() == 4);  // steps 0, 3, 6, 9
  CHECK(t.weights[0][1] == Approx(0.3));
  CHECK(t.weights[1][3] == 0.5);
  // Every step when there are few.
  CHECK(weights_from_trace_csv(csv, "t.csv").time_s.size() == 10);
  // An FS trace: weight columns with empty cells only.
  CHECK(weights_from_trace_csv("step,time_s,w0\n0,0,\n1,0.033,\n", "fs.csv").weights.empty());
  CHECK_THROWS_WITH(weights_from_trace_csv("step,time_s,w0\n0,0,0.2\n1,0.033,\n", "mixed.csv"),
                    Catch::Contains("mixed.csv:3") && Catch::Contains("empty weight"));
  CHECK_THROWS_WITH(weights_from_trace_csv("step,time_s,w0\n0,0,0.2\n1,0.033,x\n", "bad.csv"),
                    Catch::Contains("bad.csv:3") && Catch::Contains("'w0'") && Catch::Contains("'x' is not a number"));
  CHECK_THROWS_WITH(weights_from_trace_csv("step,time_s,w0\n0,0\n", "short.csv"),
                    Catch::Contains("short.csv:2") && Catch::Contains("2 cells"));
  CHECK_THROWS_WITH(weights_from_trace_csv("step,w0\n0,0.2\n", "n.csv"), Catch::Contains("no time_s column"));
  CHECK_THROWS_WITH(weights_from_trace_csv("", "e.csv"), Catch::Contains("empty trace"));
}

TEST_CASE("report: the readings of results/paper's manifest", "[report]") {
  const nlohmann::json manifest = nlohmann::json::parse(read_file(kPaperFolder / "manifest.json"));
  const Readings r = readings_of(manifest.at("config"), "manifest.json");
  CHECK(r.methods == std::vector<std::string>{"FP-AW", "FP", "FS", "AF"});
  auto row = [&](const std::string& name) {
    for (const ReadingRow& x : r.rows)
      if (x.name == name) return x.values;
    FAIL("no reading row " << name);
    return std::vector<std::string>{};
  };
  // Each value is the manifest's own: FP-AW's fit and validation point, the shared protection
  // basis, the shapes' box; blank for a method without the key.
  const nlohmann::json& fp_aw = manifest["config"]["methods"][0]["config"];
  CHECK(row("weight fit") == std::vector<std::string>{fp_aw["adaptive_weights"]["fit"], "", "", ""});
  CHECK(row("validation point (Algorithm 1, line 11)")[0] == fp_aw["adaptive_weights"]["validation"].get<std::string>());
  const nlohmann::json& protection = fp_aw["planner"]["basis"][1];
  REQUIRE(protection["name"] == "protection");
  const std::string kind = protection["neighbours"]["kind"];
  const std::vector<std::string> f2 = row("f protection: neighbours, zeta [1/m2]");
  CHECK(f2[0].rfind(kind, 0) == 0);
  CHECK(f2[0] == f2[1]);
  CHECK(f2[2].empty());
  CHECK(row("box half-size [m]")[2].find(" x ") != std::string::npos);
  CHECK(row("kind") == std::vector<std::string>{"fp-aw", "fp", "fs", "af"});
  bool trials = false, costs = false;
  for (const auto& [name, value] : r.experiment) {
    if (name == "trials") trials = value == std::to_string(manifest["config"]["experiment"]["trials"].get<int>());
    if (name == "true_costs") costs = value == "protection, obstacle, violation";
    CHECK(name != "environments");
  }
  CHECK(trials);
  CHECK(costs);
  CHECK_THROWS_WITH(readings_of(nlohmann::json::object(), "m.json"), Catch::Contains("m.json") && Catch::Contains("config.methods"));
}

TEST_CASE("report: results/paper's page, the paper's own claim values and the order of its parts", "[report]") {
  const ReportInput in = read_report_input({kPaperFolder, kClaims, std::nullopt, 0.05});
  CHECK(in.paper_claim_reason.empty());
  REQUIRE(in.paper_claim_values.size() == in.claims.results.size());
  // The claims' values on the paper's printed tables (tests/experiment/claims_test.cpp has them).
  const std::map<std::string, double> paper = {{"a-direction", 1 - 5.02 / 15.18}, {"a-magnitude", 0.77},
                                               {"b-direction", 1 - 27.00 / 40.22}, {"b-magnitude", 1 - 27.00 / 40.22},
                                               {"c", 82.98 / 46.36},               {"d", 5.02 / 4.22}};
  for (std::size_t k = 0; k < in.claims.results.size(); ++k) {
    INFO(in.claims.results[k].claim.id);
    REQUIRE(in.paper_claim_values[k]);
    CHECK(std::fabs(*in.paper_claim_values[k] - paper.at(in.claims.results[k].claim.id)) < 0.005);
  }
  CHECK(in.notes.empty());  // the committed tables.csv is the records' tables
  CHECK(in.figures.size() == 4);
  const std::string page = report_to_html(in);
  CHECK(page == report_to_html(in));  // no clock in it
  // The claims first, then Tables 1 and 2, the spread, the figures, the provenance.
  std::size_t last = 0;
  for (const char* part : {"id=\"claims-table\"", "id=\"table1\"", "id=\"table2\"", "id=\"spread\"", "id=\"figures\"",
                           "id=\"provenance\""}) {
    INFO(part);
    const std::size_t at = page.find(part);
    REQUIRE(at != std::string::npos);
    CHECK(at > last);
    last = at;
  }
  CHECK(page.find("<script src") == std::string::npos);
  CHECK(page.find("formbench trial --from " + kPaperFolder.string() + " --run env1__FP-AW__protection__t0") != std::string::npos);
  CHECK(page.find(in.runs.config_digest) != std::string::npos);
  // Every table cell of results/paper: 3 costs x 4 environments + Table 1's 4 rows, 4 methods,
  // and the two Total Sum rows.
  const std::regex ours("data-cell=\"");
  CHECK(std::distance(std::sregex_iterator(page.begin(), page.end(), ours), std::sregex_iterator()) == (12 + 4 + 2) * 4);
}

TEST_CASE("report: a baseline marks exactly the cells compare finds moved", "[report]") {
  const fs::path base = paper_copy("baseline");
  // One cell's relative cost moved by 13% in the baseline's tables.csv (whatever the folder's
  // numbers are); its TOTAL row left alone.
  std::string csv = read_file(base / "tables.csv");
  const std::size_t row = csv.find("\nprotection,env1,FP-AW,");
  REQUIRE(row != std::string::npos);
  std::vector<std::string> fields;
  std::istringstream line(csv.substr(row + 1, csv.find('\n', row + 1) - row - 1));
  for (std::string f; std::getline(line, f, ',');) fields.push_back(f);
  REQUIRE(fields.size() > 5);  // true_cost,environment,method,mean,std,relative,...
  const std::string moved_relative = format_value(std::stod(fields[5]) * 1.13);
  csv = replace_once(csv, join(std::vector<std::string>(fields.begin(), fields.begin() + 6), ","),
                     join(std::vector<std::string>(fields.begin(), fields.begin() + 5), ",") + "," + moved_relative);
  write_file_atomically(base / "tables.csv", csv);
  const ReportInput in = read_report_input({kPaperFolder, kClaims, base, 0.05});
  REQUIRE(in.baseline);
  std::vector<std::string> moved;
  for (const CellComparison& c : in.baseline->cells)
    if (!c.moves.empty()) moved.push_back(c.true_cost + "," + c.environment + "," + c.method);
  CHECK(moved == std::vector<std::string>{"protection,env1,FP-AW"});
  const std::string page = report_to_html(in);
  // Table 1 and Table 2 mark the cell, the every-cell table its row, the baseline table lists it.
  const std::regex marked("class=\"[^\"]*moved[^\"]*\" data-cell=\"protection,env1,FP-AW\"");
  CHECK(std::distance(std::sregex_iterator(page.begin(), page.end(), marked), std::sregex_iterator()) == 2);
  CHECK(page.find("<tr data-row=\"protection,env1,FP-AW\" class=\"moved\"") != std::string::npos);
  CHECK(page.find("1 of ") != std::string::npos);
  // With a tolerance past the move, nothing is marked.
  const ReportInput loose = read_report_input({kPaperFolder, kClaims, base, 0.5});
  CHECK(report_to_html(loose).find(" moved\" data-cell") == std::string::npos);
  CHECK_THROWS_WITH(read_report_input({kPaperFolder, kClaims, base / "nothing", 0.05}), Catch::Contains("no tables.csv"));
  fs::remove_all(base);
}

TEST_CASE("report: traces of the folder's runs are drawn, others are noted, bad input throws", "[report]") {
  const fs::path dir = paper_copy("traces");
  fs::create_directories(dir / "traces");
  std::string trace = "step,time_s,w0,w1,w2,w3,w4,surrogate\n";
  for (int k = 0; k < 5; ++k) trace += std::to_string(k) + "," + std::to_string(0.033 * k) + ",0.2,0.2,0.2,0.2,0.2,1\n";
  write_file_atomically(dir / "traces/env2__FP-AW__violation__t1.csv", trace);
  write_file_atomically(dir / "traces/someone-else.csv", trace);
  ReportInput in = read_report_input({dir, kClaims, std::nullopt, 0.05});
  REQUIRE(in.traces.size() == 1);
  CHECK(in.traces[0].method == "FP-AW");
  CHECK(in.traces[0].basis == std::vector<std::string>{"proximity", "protection", "obstacle", "agent_avoidance", "payload_avoidance"});
  REQUIRE(in.notes.size() == 1);
  CHECK(in.notes[0].find("someone-else.csv") != std::string::npos);
  CHECK(report_to_html(in).find("env2__FP-AW__violation__t1 (all 5 steps)") != std::string::npos);

  // A trace that is not one, a damaged figure, a damaged record, a stale tables.csv.
  write_file_atomically(dir / "traces/env2__FP-AW__violation__t1.csv", "step,time_s,w0\n0,0,zero\n");
  CHECK_THROWS_WITH(read_report_input({dir, kClaims, std::nullopt, 0.05}),
                    Catch::Contains("env2__FP-AW__violation__t1.csv:2") && Catch::Contains("not a number"));
  fs::remove_all(dir / "traces");
  const std::string png = read_file(dir / "figures/costs_env3.png");
  write_file_atomically(dir / "figures/costs_env3.png", png.substr(0, png.size() / 2));
  CHECK_THROWS_WITH(read_report_input({dir, kClaims, std::nullopt, 0.05}), Catch::Contains("costs_env3.png"));
  write_file_atomically(dir / "figures/costs_env3.png", png);
  const fs::path record = dir / "runs/env3__FS__all__t2.json";
  const std::string text = read_file(record);
  write_file_atomically(record, replace_once(text, "\"reason\": \"\"", "\"reason\": \"edited\""));
  CHECK_THROWS_WITH(read_report_input({dir, kClaims, std::nullopt, 0.05}), Catch::Contains("env3__FS__all__t2.json"));
  write_file_atomically(record, text);
  const std::string csv = read_file(dir / "tables.csv");
  write_file_atomically(dir / "tables.csv", csv.substr(0, csv.size() / 2));
  in = read_report_input({dir, kClaims, std::nullopt, 0.05});
  REQUIRE(in.notes.size() == 1);
  CHECK(in.notes[0].find("tables.csv differs") != std::string::npos);
  CHECK_THROWS_WITH(read_report_input({dir / "absent", kClaims, std::nullopt, 0.05}), Catch::Contains("no such folder"));
  fs::remove_all(dir);
}
