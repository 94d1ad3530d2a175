// Bad input through the real CLI: every case of tests/bad_inputs/cases.txt must exit 2 with one
// located line on stderr, print nothing else, never crash, and create no output. Plus generated
// cases that are too big to commit (a huge file, deep nesting, binary junk) and the promise that
// a bad experiment never touches an existing output folder.
#include <catch2/catch.hpp>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_process.hpp"

using namespace formbench::cli_test;
namespace fs = std::filesystem;

namespace {

const fs::path kCorpus = source_dir() / "tests/bad_inputs";

struct BadInputCase {
  int line = 0;
  std::string kind, file;
  std::vector<std::string> args, expected;
};

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, const std::string& sep) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto at = s.find(sep, start);
    parts.push_back(trim(s.substr(start, at - start)));
    if (at == std::string::npos) return parts;
    start = at + sep.size();
  }
}

std::vector<BadInputCase> read_cases(const fs::path& manifest) {
  std::ifstream in(manifest);
  REQUIRE(in);
  std::vector<BadInputCase> cases;
  std::string text;
  int line = 0;
  while (std::getline(in, text)) {
    ++line;
    if (trim(text).empty() || trim(text)[0] == '#') continue;
    const auto fields = split(text, "|");
    INFO(manifest.string() << ":" << line << ": " << text);
    REQUIRE(fields.size() == 4);
    BadInputCase c;
    c.line = line;
    c.kind = fields[0];
    c.file = fields[1];
    std::istringstream args(fields[2]);
    for (std::string a; args >> a;) c.args.push_back(a);
    c.expected = split(fields[3], " && ");
    REQUIRE((c.kind == "env" || c.kind == "method" || c.kind == "run" || c.kind == "trial"));
    REQUIRE(!c.expected.front().empty());
    cases.push_back(c);
  }
  return cases;
}

std::vector<std::string> command_for(const BadInputCase& c, const fs::path& out) {
  std::vector<std::string> cmd;
  if (c.kind == "env") cmd = {"env", "validate", c.file};
  if (c.kind == "method")
    cmd = {"trial", "--env", "../../environments/env1.yaml", "--method", c.file, "--steps", "3",
           "--true-cost", "protection"};
  if (c.kind == "run") cmd = {"run", c.file, "--jobs", "1", "--quiet"};
  if (c.kind == "trial") cmd = {"trial", "--env", c.file};
  for (std::string a : c.args) {
    const auto at = a.find("{out}");
    if (at != std::string::npos) a.replace(at, 5, out.string());
    cmd.push_back(a);
  }
  return cmd;
}

/// What every rejected input must look like: exit 2, one "formbench: error:" line, no crash.
void check_rejected(const CliResult& r, const std::vector<std::string>& expected) {
  INFO(describe(r));
  CHECK(r.signal == 0);
  CHECK(r.exit_code == 2);
  CHECK(r.out.empty());
  CHECK(r.err.rfind("formbench: error: ", 0) == 0);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK((!r.err.empty() && r.err.back() == '\n'));
  for (const char* crash : {"internal error", "terminate called", "Sanitizer", "runtime error:", "Aborted"})
    CHECK(r.err.find(crash) == std::string::npos);
  for (const auto& e : expected) {
    INFO("expected substring: " << e);
    CHECK(r.err.find(e) != std::string::npos);
  }
}

void run_manifest(const fs::path& manifest) {
  const auto before = snapshot(kCorpus);
  const auto cases = read_cases(manifest);
  const fs::path scratch = scratch_dir("bad-inputs");
  int n = 0;
  for (const auto& c : cases) {
    const fs::path out = scratch / ("out-" + std::to_string(c.line));
    INFO(manifest.filename().string() << ":" << c.line << ": " << c.kind << " " << c.file);
    check_rejected(run_cli(command_for(c, out), kCorpus), c.expected);
    CHECK_FALSE(fs::exists(out));
    // The corpus's own output entry: a bad experiment that ran anyway would write here.
    CHECK_FALSE(fs::exists(kCorpus / "experiment/never-written"));
    ++n;
  }
  INFO("cases run: " << n);
  CHECK(n == static_cast<int>(cases.size()));
  // Nothing in the corpus was created, changed or removed.
  CHECK(snapshot(kCorpus) == before);
}

}  // namespace

TEST_CASE("every bad input of tests/bad_inputs/cases.txt exits 2 with one located line", "[cli][bad-input]") {
  run_manifest(kCorpus / "cases.txt");
}

TEST_CASE("the corpus is complete: at least 40 cases and every file used and the valid bases load",
          "[cli][bad-input]") {
  const auto cases = read_cases(kCorpus / "cases.txt");
  CHECK(cases.size() >= 40);
  std::set<std::string> used;
  for (const auto& c : cases) used.insert(c.file);
  for (const char* sub : {"env", "method", "experiment"})
    for (const auto& e : fs::directory_iterator(kCorpus / sub)) {
      const std::string rel = std::string(sub) + "/" + e.path().filename().string();
      if (e.path().filename() == "valid_base.yaml" || e.path().extension() != ".yaml") continue;
      INFO(rel << " is in no case: add it to cases.txt or delete it");
      CHECK(used.count(rel) == 1);
    }
  // Each bad file is a small edit of a valid base: the base itself must pass, so the edit is
  // what gets rejected.
  const fs::path out = scratch_dir("bases") / "out";
  const auto env = run_cli({"env", "validate", "env/valid_base.yaml"}, kCorpus);
  INFO(describe(env));
  CHECK(env.exit_code == 0);
  const auto exp = run_cli({"run", "experiment/valid_base.yaml", "-q", "-j", "1", "--set",
                            "output=" + out.string()}, kCorpus);
  INFO(describe(exp));
  CHECK(exp.exit_code == 0);
  CHECK(fs::is_regular_file(out / "tables.csv"));
}

TEST_CASE("generated bad inputs: a huge file and deep nesting and binary junk", "[cli][bad-input]") {
  const fs::path dir = scratch_dir("generated");
  const std::string base = slurp(kCorpus / "env/valid_base.yaml");
  REQUIRE(!base.empty());
  SECTION("a file over the 4 MiB input limit is refused by its size, before parsing") {
    std::ofstream huge(dir / "huge.yaml");
    huge << base;
    const std::string comment = "# " + std::string(1000, 'x') + "\n";
    for (int i = 0; i < 4300; ++i) huge << comment;  // 4.3 MB
    huge.close();
    check_rejected(run_cli({"env", "validate", (dir / "huge.yaml").string()}),
                   {"huge.yaml: file is ", "larger than the 4194304-byte limit"});
    // The same file named by an experiment.
    std::ofstream e(dir / "experiment.yaml");
    e << "name: huge\nseed: 1\nsteps: 5\ntrials: 1\nenvironments: [huge.yaml]\n"
         "methods: [" << (source_dir() / "configs/methods/fs.yaml").string() << "]\n"
         "true_costs: [protection]\noutput: out\n";
    e.close();
    check_rejected(run_cli({"run", (dir / "experiment.yaml").string(), "-q"}), {"huge.yaml: ", "larger than"});
    CHECK_FALSE(fs::exists(dir / "out"));
    // And as a method file.
    check_rejected(run_cli({"trial", "--env", (kCorpus / "env/valid_base.yaml").string(), "--method",
                            (dir / "huge.yaml").string()}),
                   {"huge.yaml: ", "larger than"});
  }
  SECTION("100000 nested brackets are a syntax error, not a stack overflow") {
    std::ofstream deep(dir / "deep.yaml");
    deep << base << "generator: " << std::string(100000, '[') << std::string(100000, ']') << "\n";
    deep.close();
    check_rejected(run_cli({"env", "validate", (dir / "deep.yaml").string()}), {"deep.yaml:"});
  }
  SECTION("binary junk and NUL bytes") {
    std::string junk = "name: \x01\x02\xff\xfe\n";
    junk += std::string("arena: {x_min: -1\0, x_max: 1}\n", 30);
    for (int i = 0; i < 256; ++i) junk += static_cast<char>((i * 37) & 0xff);
    std::ofstream(dir / "junk.yaml", std::ios::binary) << junk;
    check_rejected(run_cli({"env", "validate", (dir / "junk.yaml").string()}), {"junk.yaml"});
  }
  SECTION("a special file where a YAML file is expected") {
    check_rejected(run_cli({"env", "validate", "/dev/null"}), {"/dev/null: is not a regular file"});
  }
}

TEST_CASE("a rejected experiment leaves an existing output folder untouched", "[cli][bad-input]") {
  const fs::path out = scratch_dir("untouched") / "out";
  const std::string config = (kCorpus / "experiment/valid_base.yaml").string();
  const auto first = run_cli({"run", config, "-q", "-j", "1", "--set", "output=" + out.string()});
  INFO(describe(first));
  REQUIRE(first.exit_code == 0);
  const auto before = snapshot(out);
  REQUIRE(before.size() > 4);
  // A bad value, and then a valid but different config without --force.
  check_rejected(run_cli({"run", config, "-q", "--set", "output=" + out.string(), "--set", "trials=-1"}),
                 {"field 'trials'"});
  check_rejected(run_cli({"run", config, "-q", "--set", "output=" + out.string(), "--set", "seed=8"}),
                 {"field 'output': holds results of a different config", "--force"});
  CHECK(snapshot(out) == before);
}
