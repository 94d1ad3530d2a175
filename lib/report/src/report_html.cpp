// report_to_html: the page of report.hpp. Every number is formatted here from the typed input;
// the order of the sections is the order a reader asks: does the paper hold, by how much and how
// surely, in which cells, with what spread, from which run.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "formbench/core/join.hpp"
#include "formbench/report/html.hpp"
#include "formbench/report/report.hpp"
#include "formbench/report/svg_plots.hpp"

namespace formbench {
namespace {

// Inline, so the page needs nothing but itself (a mail attachment, a file on disk).
constexpr const char* kStyle = R"css(
:root{--holds:#1a7f37;--fails:#cf222e;--unsure:#9a6700;--muted:#57606a;--line:#d0d7de;--soft:#f6f8fa}
*{box-sizing:border-box}
body{font:14px/1.45 system-ui,-apple-system,"Segoe UI",Roboto,"DejaVu Sans",sans-serif;color:#1f2328;margin:0;background:#fff}
main{max-width:1260px;margin:0 auto;padding:14px 22px 40px}
h1{font-size:23px;margin:2px 0 4px}
h2{font-size:18px;margin:30px 0 8px;padding-bottom:3px;border-bottom:1px solid var(--line)}
h3{font-size:15px;margin:18px 0 6px}
p{margin:6px 0}
.lead{font-size:15px}
.muted,.paper{color:var(--muted)}
nav{font-size:13px;color:var(--muted);margin-bottom:6px}
nav a{color:#0969da;margin-right:10px;text-decoration:none}
table{border-collapse:collapse;margin:6px 0 8px;font-variant-numeric:tabular-nums}
th,td{border:1px solid var(--line);padding:3px 7px;vertical-align:top;text-align:left}
th{background:var(--soft);font-weight:600}
th.num{text-align:right}
td.num{text-align:right;white-space:nowrap}
tfoot td{font-weight:600;background:#fbfcfd}
caption{text-align:left;font-weight:600;padding:2px 0 4px}
.verdict,.sure{display:inline-block;font-weight:700;padding:0 7px;border-radius:3px;color:#fff;white-space:nowrap}
.verdict.holds{background:var(--holds)}.verdict.fails{background:var(--fails)}
.sure{font-weight:600}.sure.high{background:#57606a}.sure.scenes{background:#8c6d1f}.sure.low{background:var(--unsure)}
.claim-id{font-weight:700;white-space:nowrap}
#claims-table{width:100%}
#claims-table td:first-child{min-width:300px}
#claims-table td:nth-child(3){min-width:190px;max-width:270px}
#claims-table td:nth-child(5){white-space:nowrap}
.why{display:block;font-size:12px;line-height:1.3;color:var(--muted)}
td.best .v{font-weight:700}
td.best .v::after{content:"\2605";color:#bf8700;margin-left:2px}
.moved{background:#fff1c2;box-shadow:inset 0 0 0 2px #d4a72c}
small.safety{display:block;font-size:11px;color:var(--muted)}
.note{border-left:4px solid #d4a72c;background:#fff8e1;padding:4px 10px;margin:6px 0}
.plots{display:flex;flex-wrap:wrap;gap:4px 10px}
svg.plot{background:#fff}
svg.plot text{font:10px system-ui,"DejaVu Sans",sans-serif;fill:#1f2328}
svg.plot .title{font-weight:600;font-size:11px}
svg.plot .grid{stroke:#eaeef2}
svg.plot .axis{stroke:#8c959f}
svg.plot .mean{stroke-width:2.2}
figure{margin:10px 0}
figure img{max-width:100%;height:auto;border:1px solid var(--line)}
figcaption{font-size:12px;color:var(--muted)}
code{background:var(--soft);padding:0 3px;border-radius:3px;font-size:13px}
details>summary{cursor:pointer;font-weight:600;margin:8px 0}
th.sortable-key{cursor:pointer}
th[aria-sort=ascending]::after{content:" \25B2";font-size:10px}
th[aria-sort=descending]::after{content:" \25BC";font-size:10px}
dl.kv{display:grid;grid-template-columns:max-content 1fr;gap:2px 14px;margin:6px 0}
dl.kv dt{color:var(--muted)}dl.kv dd{margin:0}
@media print{nav{display:none}details{display:block}}
)css";

// Sorting only: the tables are complete HTML without it. A click (or Enter) on a header sorts
// its column by each cell's data-sort (else its text), numbers before text, empty last.
constexpr const char* kScript = R"js(
(function () {
  "use strict";
  function key(cell) {
    var raw = cell.hasAttribute("data-sort") ? cell.getAttribute("data-sort") : cell.textContent.trim();
    if (raw === "") return { empty: true };
    var n = Number(raw);
    return isNaN(n) ? { text: raw.toLowerCase() } : { num: n };
  }
  function compare(a, b) {
    if (a.empty || b.empty) return (a.empty ? 1 : 0) - (b.empty ? 1 : 0);
    if (a.num !== undefined && b.num !== undefined) return a.num - b.num;
    if (a.num !== undefined) return -1;
    if (b.num !== undefined) return 1;
    return a.text < b.text ? -1 : a.text > b.text ? 1 : 0;
  }
  function sortBy(table, header, column) {
    var body = table.tBodies[0];
    var ascending = header.getAttribute("aria-sort") !== "ascending";
    var rows = Array.prototype.slice.call(body.rows).map(function (row, index) {
      return { row: row, index: index, key: key(row.cells[column]) };
    });
    rows.sort(function (a, b) {
      var ka = a.key, kb = b.key;
      if (ka.empty || kb.empty) return compare(ka, kb) || a.index - b.index;
      return (ascending ? compare(ka, kb) : compare(kb, ka)) || a.index - b.index;
    });
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (h) { h.removeAttribute("aria-sort"); });
    header.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    rows.forEach(function (r) { body.appendChild(r.row); });
  }
  Array.prototype.forEach.call(document.querySelectorAll("table.sortable"), function (table) {
    if (!table.tHead || !table.tBodies.length) return;
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (header, column) {
      header.classList.add("sortable-key");
      header.tabIndex = 0;
      header.title = "sort by this column";
      header.addEventListener("click", function () { sortBy(table, header, column); });
      header.addEventListener("keydown", function (e) {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sortBy(table, header, column); }
      });
    });
  });
})();
)js";

std::string h(std::string_view text) { return escape_html(text); }

std::string interval_text(const ClaimInterval& i) {
  if (!i.available) return "n/a";
  return "[" + fixed_text(i.interval.low) + ", " + fixed_text(i.interval.high) + "]";
}

/// "all 5 steps", "every 5th of 3000 steps".
std::string steps_drawn(const WeightTrace& t) {
  if (t.stride == 1) return "all " + std::to_string(t.steps) + " steps";
  const int tens = t.stride % 100, last = t.stride % 10;
  const char* suffix = tens >= 11 && tens <= 13 ? "th" : last == 1 ? "st" : last == 2 ? "nd" : last == 3 ? "rd" : "th";
  return "every " + std::to_string(t.stride) + suffix + " of " + std::to_string(t.steps) + " steps";
}

std::size_t index_of(const std::vector<std::string>& names, const std::string& name) {
  return static_cast<std::size_t>(std::find(names.begin(), names.end(), name) - names.begin());
}

/// How sure a verdict is, from its intervals: a level, a word for it and a sentence.
struct Sureness {
  std::string level, word, why;
};
Sureness sureness_of(const ClaimResult& r, int percent) {
  const std::string p = std::to_string(percent) + "%";
  const std::string side = r.holds ? "holding" : "failing";
  if (r.trials.available && r.trials.confident && r.environments.confident)
    return {"high", "sure", "Both " + p + " intervals lie wholly on the " + side + " side."};
  if (r.trials.available && r.trials.confident)
    return {"scenes", "sure on these scenes",
            "The " + p + " interval over trials lies on the " + side +
                " side; the one over environments crosses the bound: other scenes could change the verdict."};
  if (!r.trials.available && r.environments.confident)
    return {"scenes", "sure over environments",
            "No run records to redraw trials; the " + p + " interval over environments lies on the " + side + " side."};
  return {"low", "unsure",
          "The " + p + " interval over " + std::string(r.trials.available ? "trials" : "environments") +
              " crosses the bound: the verdict could go either way."};
}

/// Moves of compare_cells by row key "cost,environment,method".
std::map<std::string, std::string> moves_by_row(const std::optional<TablesComparison>& baseline) {
  std::map<std::string, std::string> out;
  if (!baseline) return out;
  for (const CellComparison& c : baseline->cells)
    if (!c.moves.empty()) out[c.true_cost + "," + c.environment + "," + c.method] = join(c.moves, "; ");
  return out;
}

class Page {
 public:
  explicit Page(const ReportInput& in) : in_(in), moved_(moves_by_row(in.baseline)) {
    percent_ = static_cast<int>(std::lround(100 * in.claims.bootstrap.level));
    comparison_ = in.claims.paper && in.claims.paper->applicable ? &*in.claims.paper : nullptr;
    if (comparison_)
      for (const PaperRow& row : comparison_->rows) paper_rows_[row.environment + "," + row.true_cost] = &row;
  }

  std::string render() {
    const std::string folder = in_.options.folder.string();
    os_ << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
        // The page may load nothing: a browser refuses any request a change could add.
        << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src data:; "
           "style-src 'unsafe-inline'; script-src 'unsafe-inline'\">\n"
        << "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
        << "<meta name=\"generator\" content=\"" << h(in_.generator) << "\">\n"
        << "<title>formbench report: " << h(experiment_name() + " (" + folder + ")") << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<main>\n";
    nav();
    claims();
    baseline();
    tables();
    spread();
    figures();
    provenance();
    os_ << "<p class=\"muted\">Written by " << h(in_.generator) << " with <code>formbench report " << h(folder)
        << "</code>. The page is self-contained: it loads nothing, and reads in full without JavaScript "
           "(a small script only sorts the tables when a header is clicked).</p>\n";
    os_ << "</main>\n<script>" << kScript << "</script>\n</body>\n</html>\n";
    return os_.str();
  }

 private:
  std::string experiment_name() const { return in_.manifest.experiment.empty() ? "?" : in_.manifest.experiment; }

  void nav() {
    os_ << "<nav><a href=\"#claims\">claims</a><a href=\"#tables\">Tables 1 and 2</a><a href=\"#spread\">spread over "
           "trials</a><a href=\"#figures\">figures and weights</a><a href=\"#provenance\">provenance</a>"
        << (in_.baseline ? "<a href=\"#baseline\">baseline</a>" : "") << "</nav>\n";
  }

  // ---- the claims: the first screen
  void claims() {
    const ClaimsReport& c = in_.claims;
    int holding = 0;
    for (const ClaimResult& r : c.results) holding += r.holds ? 1 : 0;
    const std::string folder = in_.options.folder.string();
    os_ << "<section id=\"claims\">\n<h1>Do the paper's claims hold on <code>" << h(folder) << "</code>?</h1>\n"
        << "<p class=\"lead\"><strong>" << holding << " of " << c.results.size()
        << " claims hold.</strong> formbench checks the claims of <em>Solving the Right Problem with Multi-Robot "
           "Formations</em> (Cornwall and Bos) on this result folder: experiment <code>"
        << h(experiment_name()) << "</code>, " << in_.tables.environments.size() << " environments &times; "
        << in_.tables.methods.size() << " methods (" << h(join(in_.tables.methods, ", ")) << ") &times; "
        << h(!in_.manifest.config.is_null() ? readings_value("trials") : "?") << " trials of "
        << in_.runs.steps << " steps, run " << h(in_.manifest.start_time) << " on "
        << h(in_.manifest.host) << ".</p>\n";
    for (const std::string& note : in_.notes) os_ << "<p class=\"note\">" << h(note) << "</p>\n";
    os_ << "<table class=\"sortable\" id=\"claims-table\">\n<thead><tr><th>claim</th><th>verdict</th><th>how sure</th>"
        << "<th class=\"num\">value</th><th>holds if</th><th class=\"num\">" << percent_
        << "% interval over trials</th><th class=\"num\">" << percent_ << "% interval over environments</th>"
        << "<th class=\"num\">environments where it holds</th><th class=\"num\">on the paper's own tables</th></tr>"
        << "</thead>\n<tbody>\n";
    for (std::size_t k = 0; k < c.results.size(); ++k) {
      const ClaimResult& r = c.results[k];
      const Sureness s = sureness_of(r, percent_);
      const std::string verdict = r.holds ? "holds" : "fails";
      os_ << "<tr data-claim=\"" << h(r.claim.id) << "\"><td data-sort=\"" << h(r.claim.id) << "\"><span class=\"claim-id\">("
          << h(r.claim.id) << ")</span> " << h(r.claim.text) << "</td>"
          << "<td data-sort=\"" << verdict << "\"><span class=\"verdict " << verdict << "\">" << verdict << "</span></td>"
          << "<td data-sort=\"" << s.level << "\"><span class=\"sure " << s.level << "\">" << h(s.word)
          << "</span><span class=\"why\">" << h(s.why) << "</span></td>"
          << "<td class=\"num\" data-sort=\"" << sort_key(r.value) << "\">" << fixed_text(r.value) << "</td>"
          << "<td>" << h(r.claim.rule.describe()) << "</td>"
          << "<td class=\"num\" data-sort=\"" << (r.trials.available ? sort_key(r.trials.interval.low) : "") << "\">"
          << interval_text(r.trials) << "</td>"
          << "<td class=\"num\" data-sort=\"" << sort_key(r.environments.interval.low) << "\">"
          << interval_text(r.environments) << "</td>"
          << "<td class=\"num\" data-sort=\"" << r.vote.holding << "\">" << r.vote.holding << " of "
          << r.vote.environments.size() << "</td>";
      const std::optional<double> paper = k < in_.paper_claim_values.size() ? in_.paper_claim_values[k] : std::nullopt;
      if (paper)
        os_ << "<td class=\"num\" data-sort=\"" << sort_key(*paper) << "\">" << fixed_text(*paper) << " <span class=\"paper\">("
            << (r.claim.rule.holds(*paper) ? "holds" : "fails") << ")</span></td>";
      else
        os_ << "<td class=\"num paper\" data-sort=\"\">n/a</td>";
      os_ << "</tr>\n";
    }
    os_ << "</tbody>\n</table>\n";
    os_ << "<p class=\"muted\">How to read it: each claim's value comes from the relative-cost tables below "
           "(a cell is the mean over trials divided by the best method's mean in its row); it holds when the value "
           "meets the bound the claims file <code>"
        << h(c.claims_file) << "</code> sets from the paper's words. The intervals are " << percent_
        << "% bootstrap percentile intervals (" << c.bootstrap.resamples << " resamples, seed " << c.bootstrap.seed
        << "): over trials (these scenes, trials redrawn) and over environments (scenes redrawn, then trials). "
           "<em>Sure</em>: the whole interval gives the verdict. \"Environments where it holds\" checks the claim on "
           "each environment alone (the environment vote of claims.json). "
        << (in_.paper_claim_reason.empty()
                ? std::string("The last column is the claim's value on the paper's own Tables 1 and 2.")
                : "No value on the paper's own tables: " + h(in_.paper_claim_reason) + ".")
        << "</p>\n";
    readings();
    if (in_.claims.paper)
      os_ << "<p><strong>Against the paper's tables, row by row:</strong> "
          << h(in_.claims.paper->applicable ? in_.claims.paper->summary() : "not compared: " + in_.claims.paper->reason)
          << ".</p>\n";
    os_ << "</section>\n";
  }

  std::string readings_value(const std::string& key) const {
    for (const auto& [name, value] : in_.readings.experiment)
      if (name == key) return value;
    return "?";
  }

  void readings() {
    const Readings& r = in_.readings;
    os_ << "<h3>The readings these verdicts ran under</h3>\n<p class=\"muted\">From the resolved config in "
           "<code>manifest.json</code>; docs/fidelity.md says which reading is literal, text-consistent or "
           "privileged.</p>\n<table class=\"sortable\" id=\"readings-table\">\n<thead><tr><th>reading</th>";
    for (const std::string& m : r.methods) os_ << "<th>" << h(m) << "</th>";
    os_ << "</tr></thead>\n<tbody>\n";
    for (const ReadingRow& row : r.rows) {
      os_ << "<tr><td>" << h(row.name) << "</td>";
      for (const std::string& v : row.values) os_ << "<td>" << (v.empty() ? "<span class=\"muted\">-</span>" : h(v)) << "</td>";
      os_ << "</tr>\n";
    }
    os_ << "</tbody>\n</table>\n<details><summary>Experiment settings (" << r.experiment.size()
        << ")</summary>\n<dl class=\"kv\">";
    for (const auto& [name, value] : r.experiment) os_ << "<dt>" << h(name) << "</dt><dd>" << h(value) << "</dd>";
    os_ << "</dl>\n</details>\n";
  }

  // ---- the baseline
  void baseline() {
    if (!in_.baseline) return;
    const TablesComparison& b = *in_.baseline;
    std::size_t moved = 0;
    for (const CellComparison& c : b.cells) moved += c.moves.empty() ? 0 : 1;
    os_ << "<section id=\"baseline\">\n<h2>Against the baseline <code>" << h(in_.options.baseline->string())
        << "</code></h2>\n<p><strong>" << moved << " of " << b.cells.size() << " rows moved</strong> more than the "
        << "tolerance " << format_number(b.tolerance) << " (|current - baseline| &gt; tolerance &times; max(1, "
        << "|baseline|), a row missing on one side, or a changed failed count: <code>formbench compare</code>'s rule, "
        << "on the two folders' tables.csv). Moved cells are marked <span class=\"moved\">&nbsp;so&nbsp;</span> in "
        << "the tables below.</p>\n";
    if (moved > 0) {
      os_ << "<table class=\"sortable\" id=\"baseline-table\">\n<thead><tr><th>true cost</th><th>environment</th>"
             "<th>method</th><th class=\"num\">current</th><th class=\"num\">baseline</th><th>what moved</th></tr>"
             "</thead>\n<tbody>\n";
      for (const CellComparison& c : b.cells) {
        if (c.moves.empty()) continue;
        os_ << "<tr data-row=\"" << h(c.true_cost + "," + c.environment + "," + c.method) << "\"><td>" << h(c.true_cost)
            << "</td><td>" << h(c.environment) << "</td><td>" << h(c.method) << "</td><td class=\"num\" data-sort=\""
            << sort_key(c.current_relative) << "\">" << fixed_text(c.current_relative) << "</td><td class=\"num\" data-sort=\""
            << sort_key(c.baseline_relative) << "\">" << fixed_text(c.baseline_relative) << "</td><td>"
            << h(join(c.moves, "; ")) << "</td></tr>\n";
      }
      os_ << "</tbody>\n</table>\n";
    }
    os_ << "</section>\n";
  }

  // ---- Tables 1 and 2
  /// The cell's safety line: mean collisions and boundary violations per run.
  std::string safety_line(const TableCell& c) const {
    std::vector<std::string> parts;
    for (const auto& [counter, label] : {std::pair<const char*, const char*>{"collision", "coll"}, {"boundary", "bnd"}}) {
      auto it = c.safety.find(counter);
      if (it != c.safety.end()) parts.push_back(std::string(label) + " " + format_number(std::round(it->second * 10) / 10));
    }
    return parts.empty() ? "" : "<small class=\"safety\">" + h(join(parts, " \xC2\xB7 ")) + "</small>";
  }

  /// Our relative cost of one cell (best of its row marked, moved cells marked, safety below).
  std::string our_cell(const TableCell* c, const std::string& key, bool best, bool with_safety) const {
    auto moved = moved_.find(key);
    std::string classes = "num";
    if (best) classes += " best";
    if (moved != moved_.end()) classes += " moved";
    std::ostringstream os;
    os << "<td class=\"" << classes << "\" data-cell=\"" << h(key) << "\" data-sort=\""
       << sort_key(c ? c->relative : std::nullopt) << "\"";
    if (moved != moved_.end()) os << " title=\"moved: " << h(moved->second) << "\"";
    os << "><span class=\"v\">" << fixed_text(c ? c->relative : std::nullopt) << "</span>"
       << (c && with_safety ? safety_line(*c) : "") << "</td>";
    return os.str();
  }

  std::string paper_cell(std::optional<double> value, const std::string& key, bool best, bool corrected) const {
    std::ostringstream os;
    os << "<td class=\"num paper" << (best ? " best" : "") << "\" data-paper=\"" << h(key) << "\" data-sort=\""
       << sort_key(value) << "\"><span class=\"v\">" << fixed_text(value) << "</span>"
       << (corrected ? "<sup title=\"corrected: see the note under Table 2\">*</sup>" : "") << "</td>";
    return os.str();
  }

  /// The paper's relative cost of (environment, our true cost, method): the corrected value, and
  /// whether it differs from the printed one.
  std::pair<std::optional<double>, bool> paper_value(const std::string& env, const std::string& cost,
                                                     const std::string& method, bool table1) const {
    if (!comparison_ || !in_.paper) return {std::nullopt, false};
    auto row = paper_rows_.find(env + "," + cost);
    if (row == paper_rows_.end()) return {std::nullopt, false};
    const PaperTables& p = *in_.paper;
    const std::size_t m = index_of(p.methods, method), e = index_of(p.environments, env);
    std::size_t c = 0;
    while (c < p.true_costs.size() && p.true_costs[c].label != row->second->label) ++c;
    if (m >= p.methods.size() || e >= p.environments.size() || c >= p.true_costs.size()) return {std::nullopt, false};
    const double printed = table1 ? p.table1[e][m] : p.table2[e][c][m];
    return {p.relative[e][c][m], p.relative[e][c][m] != printed};
  }

  std::string paper_label(const std::string& cost) const {
    if (comparison_)
      for (const PaperRow& row : comparison_->rows)
        if (row.true_cost == cost) return row.label;
    return "";
  }

  /// One row of Table 1 (with_cost_column false) or Table 2: our cells and, beside each, the paper's.
  void table_row(const std::string& env, const std::string& cost, bool with_cost_column) {
    const std::vector<std::string>& methods = in_.tables.methods;
    std::vector<const TableCell*> ours;
    std::vector<std::optional<double>> paper;
    std::vector<bool> corrected;
    for (const std::string& m : methods) {
      ours.push_back(in_.tables.find(cost, env, m));
      const auto [value, fixed] = paper_value(env, cost, m, !with_cost_column);
      paper.push_back(value);
      corrected.push_back(fixed);
    }
    auto lowest = [](const std::vector<std::optional<double>>& values) {
      std::optional<double> low;
      for (const auto& v : values)
        if (v && (!low || *v < *low)) low = v;
      return low;
    };
    std::vector<std::optional<double>> our_values;
    for (const TableCell* c : ours) our_values.push_back(c ? c->relative : std::nullopt);
    const std::optional<double> our_best = lowest(our_values), paper_best = lowest(paper);
    const std::string label = paper_label(cost);
    os_ << "<tr data-row=\"" << h(cost + "," + env) << "\"><td>" << h(env) << "</td>";
    if (with_cost_column)
      os_ << "<td data-sort=\"" << h(cost) << "\">" << h(cost) << (label.empty() ? "" : " <span class=\"muted\">(" + h(label) + ")</span>")
          << "</td>";
    for (std::size_t k = 0; k < methods.size(); ++k) {
      os_ << our_cell(ours[k], cost + "," + env + "," + methods[k], our_values[k] && our_values[k] == our_best, true);
      if (comparison_) os_ << paper_cell(paper[k], cost + "," + env + "," + methods[k], paper[k] && paper[k] == paper_best, corrected[k]);
    }
    os_ << "</tr>\n";
  }

  void table_head(bool with_cost_column) {
    os_ << "<thead><tr><th>environment</th>" << (with_cost_column ? "<th>true cost</th>" : "");
    for (const std::string& m : in_.tables.methods)
      os_ << "<th class=\"num\">" << h(m) << "</th>" << (comparison_ ? "<th class=\"num paper\">" + h(m) + ", paper</th>" : "");
    os_ << "</tr></thead>\n";
  }

  /// The Total Sum row: ours (the total of one true cost, or the overall one) beside the paper's
  /// printed one, or its sum over the rows compared when the folder has only some of them.
  void total_row(const CostSelector& cost, bool with_cost_column, const std::vector<double>& printed,
                 const std::vector<double>& compared) {
    os_ << "<tfoot><tr><td" << (with_cost_column ? " colspan=\"2\"" : "") << ">Total Sum"
        << (comparison_ && printed.empty() ? " <span class=\"muted\">(paper: over the rows compared)</span>" : "") << "</td>";
    const std::vector<double>& paper = printed.empty() ? compared : printed;
    for (const std::string& m : in_.tables.methods) {
      const TableCell* c = cost.is_every() ? in_.tables.find_overall(m) : in_.tables.find_total(cost.name(), m);
      const std::string key = cost.word() + "," + kTotalEnvironmentWord + "," + m;  // as tables.csv names the row
      os_ << our_cell(c, key, false, false);
      if (comparison_) {
        const std::size_t k = index_of(comparison_->methods, m);
        os_ << paper_cell(k < paper.size() ? std::optional<double>(paper[k]) : std::nullopt, key, false, false);
      }
    }
    os_ << "</tr></tfoot>\n";
  }

  void tables() {
    const Tables& t = in_.tables;
    os_ << "<section id=\"tables\">\n<h2>Tables 1 and 2: relative costs"
        << (comparison_ ? ", ours beside the paper's printed values" : "") << "</h2>\n";
    os_ << "<p class=\"muted\">" << h(t.relative_rule.describe()) << ". <span class=\"v\" style=\"font-weight:700\">"
        << "&#9733;</span> marks the lowest relative cost of a row (ours and the paper's apart); "
           "under each of our cells, the mean collisions (coll) and boundary violations (bnd) per run, the "
           "Robotarium's safety counters. "
        << (comparison_ ? "Grey columns: the paper's printed values (configs/claims/paper_tables.yaml)." : "")
        << (in_.baseline ? " Highlighted: a cell that moved against the baseline (hover for how much)." : "") << "</p>\n";
    // Table 1: the paper's Table 1 cost (P) when the folder has it, else the folder's first cost.
    std::string table1_cost = t.true_costs.empty() ? "" : t.true_costs.front();
    if (comparison_)
      for (const PaperRow& row : comparison_->rows)
        if (row.table1) table1_cost = row.true_cost;
    if (!table1_cost.empty()) {
      os_ << "<table class=\"sortable\" id=\"table1\">\n<caption>Table 1: relative " << h(table1_cost) << " cost"
          << "</caption>\n";
      table_head(false);
      os_ << "<tbody>\n";
      for (const std::string& env : t.environments) table_row(env, table1_cost, false);
      os_ << "</tbody>\n";
      total_row(CostSelector::one(table1_cost), false, comparison_ ? comparison_->printed_table1 : std::vector<double>{},
                comparison_ ? comparison_->paper_table1 : std::vector<double>{});
      os_ << "</table>\n";
    }
    os_ << "<table class=\"sortable\" id=\"table2\">\n<caption>Table 2: relative cost over every true cost ("
        << h(join(t.true_costs, ", ")) << ")</caption>\n";
    table_head(true);
    os_ << "<tbody>\n";
    for (const std::string& env : t.environments)
      for (const std::string& cost : t.true_costs) table_row(env, cost, true);
    os_ << "</tbody>\n";
    total_row(CostSelector::every(), true, comparison_ ? comparison_->printed_table2 : std::vector<double>{},
              comparison_ ? comparison_->paper_table2 : std::vector<double>{});
    os_ << "</table>\n";
    if (comparison_ && in_.paper)
      for (const PaperTables::Correction& fix : in_.paper->corrections)
        os_ << "<p class=\"muted\">* The paper's " << h(fix.environment) << " " << h(fix.true_cost)
            << " row, corrected: " << h(fix.why) << "</p>\n";
    cells_table();
    os_ << "</section>\n";
  }

  /// Every row of tables.csv, its columns and numbers as the file writes them.
  void cells_table() {
    const Tables& t = in_.tables;
    std::vector<std::string> columns = {"true_cost", "environment", "method", "mean", "std", "relative",
                                        "trials", "failed", "rank", "mean_rank"};
    for (const std::string& s : t.safety_counters) columns.push_back("safety_" + s);
    const std::vector<const TableCell*> rows = table_rows(t);
    os_ << "<details><summary>Every cell, as tables.csv writes it (" << rows.size()
        << " rows: mean and std over trials, relative cost, trials, failed runs, rank in its row, safety "
           "counters per run)</summary>\n<table class=\"sortable\" id=\"cells-table\">\n<thead><tr>";
    for (const std::string& c : columns) os_ << "<th" << (c == "true_cost" || c == "environment" || c == "method" ? "" : " class=\"num\"") << ">" << h(c) << "</th>";
    os_ << "</tr></thead>\n<tbody>\n";
    auto opt = [](const std::optional<double>& v) { return v ? format_number(*v) : std::string(); };
    for (const TableCell* c : rows) {
      const std::string key = true_cost_word(*c) + "," + environment_word(*c) + "," + c->method;
      const bool moved = moved_.count(key) > 0;
      os_ << "<tr data-row=\"" << h(key) << "\"" << (moved ? " class=\"moved\" title=\"moved: " + h(moved_.at(key)) + "\"" : "")
          << ">";
      std::vector<std::string> values = {true_cost_word(*c), environment_word(*c), c->method, opt(c->mean), opt(c->std),
                                         opt(c->relative), std::to_string(c->trials), std::to_string(c->failed),
                                         opt(c->rank), opt(c->mean_rank)};
      for (const std::string& s : t.safety_counters) {
        auto it = c->safety.find(s);
        values.push_back(it == c->safety.end() ? std::string() : format_number(it->second));
      }
      for (std::size_t k = 0; k < values.size(); ++k)
        os_ << "<td" << (k >= 3 ? " class=\"num\"" : "") << " data-col=\"" << h(columns[k]) << "\">" << h(values[k]) << "</td>";
      os_ << "</tr>\n";
    }
    os_ << "</tbody>\n</table>\n</details>\n";
  }

  // ---- the spread over trials
  void spread() {
    const Tables& t = in_.tables;
    os_ << "<section id=\"spread\">\n<h2>The spread over trials</h2>\n<p class=\"muted\">Each dot is one trial's "
           "mean over its steps (hover for the trial), the bar the mean over trials that the tables divide: "
           "one panel per environment, one column per method.</p>\n";
    for (const std::string& cost : t.true_costs) {
      os_ << "<h3>" << h(cost) << "</h3>\n<div class=\"plots\">\n";
      for (const std::string& env : t.environments) {
        std::vector<StripGroup> groups;
        for (std::size_t m = 0; m < t.methods.size(); ++m) {
          StripGroup g{t.methods[m], palette_colour(m), {}, {}};
          for (std::size_t k = 0; k < t.cells.size(); ++k) {
            const TableCell& cell = t.cells[k];
            if (!cell.true_cost.is_one(cost) || cell.environment != env || cell.method != t.methods[m]) continue;
            const CellTrials& trials = in_.trials[k];
            for (std::size_t i = 0; i < trials.values.size(); ++i) {
              g.values.push_back(trials.values[i]);
              g.value_notes.push_back(t.methods[m] + ", trial " + std::to_string(trials.trial_ids[i]) + ": " +
                                      format_number(trials.values[i]));
            }
          }
          groups.push_back(std::move(g));
        }
        os_ << strip_plot_svg(env + ": " + cost, "mean per step", groups) << "\n";
      }
      os_ << "</div>\n";
    }
    os_ << "</section>\n";
  }

  // ---- figures and weights
  void figures() {
    const std::string folder = in_.options.folder.string();
    os_ << "<section id=\"figures\">\n<h2>Figures: trajectories, cost traces and weights</h2>\n";
    if (in_.figures.empty())
      os_ << "<p>The folder has no <code>figures/*.png</code> (for results/paper, <code>scripts/reproduce</code> "
             "draws them; <code>scripts/plot_trajectories.py</code> and <code>scripts/plot_costs.py</code> draw any "
             "run of a folder with <code>--from DIR --run ID</code>).</p>\n";
    for (const ReportFigure& f : in_.figures)
      os_ << "<figure><img src=\"" << f.data_uri << "\" alt=\"" << h(f.name) << "\"><figcaption>" << h(f.name)
          << "</figcaption></figure>\n";
    os_ << "<h3>FP-AW's weights over time</h3>\n";
    std::string example;
    for (const RunRecord& r : in_.runs.runs)
      if (example.empty() && !r.true_cost.is_every()) example = r.id;
    if (example.empty() && !in_.runs.runs.empty()) example = in_.runs.runs.front().id;
    if (in_.traces.empty()) {
      os_ << "<p>The folder has no trace with weights (<code>traces/&lt;run id&gt;.csv</code>). To draw one: "
          << "<code>formbench trial --from " << h(folder) << " --run " << h(example) << " --trace " << h(folder)
          << "/traces/" << h(example) << ".csv</code> (it replays the run from the manifest and checks its means), "
          << "then <code>formbench report " << h(folder) << "</code> again.</p>\n";
    } else {
      os_ << "<p class=\"muted\">The surrogate's weights alpha_k at each step's plan (Algorithm 1), from "
             "<code>traces/</code>.</p>\n<div class=\"plots\">\n";
      for (const ReportTrace& tr : in_.traces) {
        std::vector<LineSeries> series;
        for (std::size_t k = 0; k < tr.trace.weights.size(); ++k)
          series.push_back({tr.basis[k], palette_colour(k), tr.trace.time_s, tr.trace.weights[k]});
        os_ << line_plot_svg(tr.run_id + " (" + steps_drawn(tr.trace) + ")", "time [s]", "weight", series,
                             PlotBox{600, 250})
            << "\n";
      }
      os_ << "</div>\n";
    }
    os_ << "</section>\n";
  }

  // ---- provenance
  void provenance() {
    const Manifest& m = in_.manifest;
    const std::string folder = in_.options.folder.string();
    auto known = [](const std::string& v) { return v.empty() ? std::string("?") : v; };
    os_ << "<section id=\"provenance\">\n<h2>Provenance</h2>\n<dl class=\"kv\">"
        << "<dt>result folder</dt><dd><code>" << h(folder) << "</code></dd>"
        << "<dt>experiment</dt><dd><code>" << h(known(m.experiment)) << "</code> from <code>" << h(known(m.source_file))
        << "</code></dd>"
        << "<dt>config digest</dt><dd><code>" << h(in_.runs.config_digest) << "</code> (FNV-1a of the resolved config)</dd>"
        << "<dt>runs made by</dt><dd>" << h(known(m.tool.name)) << " " << h(known(m.tool.version)) << ", commit <code>"
        << h(known(m.tool.commit)) << "</code></dd>"
        << "<dt>date</dt><dd>" << h(known(m.start_time)) << "</dd>"
        << "<dt>machine</dt><dd>" << h(known(m.host)) << "</dd>";
    os_ << "<dt>shards</dt><dd>" << h(m.shard.count > 1 ? "shard " + std::to_string(m.shard.index) + "/" + std::to_string(m.shard.count) : "unsharded or merged");
    if (!m.merged_from.empty()) os_ << " (merged from " << h(join(m.merged_from)) << ")";
    os_ << "</dd>";
    os_ << "<dt>this page</dt><dd>" << h(in_.generator) << "; claims <code>" << h(in_.claims.claims_file) << "</code>"
        << (in_.claims.paper ? "; the paper's tables <code>" + h(in_.claims.paper->paper_file) + "</code>" : "") << "</dd>"
        << "<dt>readings</dt><dd>the table under the claims, and manifest.json's <code>config</code> in full</dd>"
        << "</dl>\n";
    std::string example;
    for (const RunRecord& r : in_.runs.runs)
      if (example.empty() && !r.true_cost.is_every()) example = r.id;
    if (example.empty() && !in_.runs.runs.empty()) example = in_.runs.runs.front().id;
    os_ << "<p><strong>Replay any run</strong> from the manifest alone (its scenes, methods and seed), checked bit for "
           "bit against its record: <code>formbench trial --from "
        << h(folder) << " --run " << h(example) << "</code> (add <code>--trace FILE</code> for its per-step trace). "
        << "Every run id is in the list below.</p>\n";
    os_ << "<details><summary>Every run (" << in_.runs.runs.size() << ")</summary>\n<table class=\"sortable\" "
           "id=\"runs-table\">\n<thead><tr><th>run id</th><th>environment</th><th>method</th><th>true cost</th>"
           "<th class=\"num\">trial</th><th class=\"num\">seed</th><th>status</th><th class=\"num\">wall [s]</th></tr>"
           "</thead>\n<tbody>\n";
    for (std::size_t k = 0; k < in_.runs.runs.size(); ++k) {
      const RunRecord& r = in_.runs.runs[k];
      const std::optional<double> wall = k < in_.runs.wall_s.size() ? in_.runs.wall_s[k] : std::nullopt;
      os_ << "<tr><td><code>" << h(r.id) << "</code></td><td>" << h(r.environment) << "</td><td>" << h(r.method)
          << "</td><td>" << h(r.true_cost.run_word()) << "</td><td class=\"num\">" << r.trial << "</td><td class=\"num\">" << r.seed
          << "</td><td>" << (r.ok() ? "ok" : "failed: " + h(r.reason)) << "</td><td class=\"num\" data-sort=\""
          << sort_key(wall) << "\">" << (wall ? fixed_text(*wall, 3) : "n/a") << "</td></tr>\n";
    }
    os_ << "</tbody>\n</table>\n</details>\n</section>\n";
  }

  const ReportInput& in_;
  std::map<std::string, std::string> moved_;
  const PaperComparison* comparison_ = nullptr;
  std::map<std::string, const PaperRow*> paper_rows_;
  int percent_ = 95;
  std::ostringstream os_;
};

}  // namespace

std::string report_to_html(const ReportInput& input) { return Page(input).render(); }

}  // namespace formbench
