// Every key of every shipped config, broken one at a time. The keys are not listed here: a load of
// each shipped file under a KeyLog (formbench/core/yaml_reader.hpp) says what its readers read,
// field lists and keys read by hand alike, with the ranges they checked. So a new field, section,
// method kind or config file is walked without a line here. Each key gets two values of the wrong
// type and, where it has a range, values just outside each bound, in a copy of the file and (where
// the command line reaches the file) by --set. Every value of the wrong type that is refused, and
// every value outside a range (which must be refused), must give an InputError whose field is the
// key as the config writes it (or a key inside it), located at its line in the copy or at the
// --set override; and of the two wrong types at least one must be refused.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <optional>
#include <set>

#include "source_dir.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/yaml_reader.hpp"
#include "formbench/experiment/claims.hpp"
#include "formbench/experiment/experiment_config.hpp"
#include "formbench/experiment/paper_tables.hpp"
#include "formbench/methods/method_config.hpp"
#include "formbench/methods/method_registry.hpp"
#include "formbench/scene/scene_io.hpp"

using namespace formbench;
namespace fs = std::filesystem;

namespace located_errors_test {  // named: the test sources share unity translation units

using Overrides = std::vector<std::pair<std::string, std::string>>;

/// One shipped config file and the call that reads it as formbench does (throws InputError).
struct Document {
  std::string kind;  ///< "method", "experiment", "scene", "claims", "paper tables"
  fs::path file;
  std::function<void(const fs::path&, const Overrides&)> load;
  bool takes_overrides = true;  ///< the command line can --set its keys
};

std::vector<fs::path> yaml_files(const fs::path& folder, bool recursive) {
  std::vector<fs::path> files;
  auto add = [&](const fs::directory_entry& e) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  };
  if (recursive)
    for (const auto& e : fs::recursive_directory_iterator(folder)) add(e);
  else
    for (const auto& e : fs::directory_iterator(folder)) add(e);
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<Document> shipped_documents() {
  std::vector<Document> docs;
  auto method = [](const fs::path& f, const Overrides& o) { (void)load_method_config(f.string(), o); };
  auto experiment = [](const fs::path& f, const Overrides& o) {
    std::vector<std::string> sets;
    for (const auto& [k, v] : o) sets.push_back(k + "=" + v);
    (void)load_experiment(f, sets);
  };
  auto scene = [](const fs::path& f, const Overrides&) { (void)load_scene(f); };
  for (const fs::path& f : yaml_files(kSource / "configs/methods", true)) docs.push_back({"method", f, method});
  // Experiments: the smallest first, so that each key is broken in the quickest file that has it.
  std::vector<fs::path> experiments;
  for (const char* folder : {"configs", "configs/study"})
    for (const fs::path& f : yaml_files(kSource / folder, false)) {
      if (f == kSource / "configs/study/plan.yaml") continue;  // the study plan: read by scripts/study.py
      const YAML::Node root = YAML::LoadFile(f.string());
      if (!root["environments"]) FAIL("a config the walk does not know how to read: " << f);
      experiments.push_back(f);
    }
  std::stable_sort(experiments.begin(), experiments.end(), [](const fs::path& a, const fs::path& b) {
    return YAML::LoadFile(a.string())["environments"].size() < YAML::LoadFile(b.string())["environments"].size();
  });
  for (const fs::path& f : experiments) docs.push_back({"experiment", f, experiment});
  for (const fs::path& f : yaml_files(kSource / "environments", true)) docs.push_back({"scene", f, scene, false});
  const fs::path tables_file = kSource / "configs/claims/paper_tables.yaml";
  docs.push_back({"paper tables", tables_file,
                  [](const fs::path& f, const Overrides&) { (void)load_paper_tables(f); }, false});
  const Tables tables = paper_relative_tables(load_paper_tables(tables_file));
  docs.push_back({"claims", kSource / "configs/claims/paper.yaml",
                  [tables](const fs::path& f, const Overrides&) { (void)load_claims_file(f, tables); }, false});
  for (const fs::path& f : yaml_files(kSource / "configs/claims", false))
    if (f != tables_file && f != kSource / "configs/claims/paper.yaml")
      FAIL("a claims file the walk does not know how to read: " << f);
  return docs;
}

std::string slurp_text(const fs::path& file) {
  std::ifstream in(file);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// Relative file names in a document (environments, methods, paper_tables) made absolute, so that
/// a copy elsewhere reads the same files.
void absolutise(YAML::Node node, const fs::path& folder) {
  if (node.IsScalar()) {
    const std::string text = node.Scalar();
    if (text.size() > 5 && text.ends_with(".yaml") && fs::path(text).is_relative() && fs::exists(folder / text))
      node = (folder / text).lexically_normal().string();
  } else if (node.IsSequence() || node.IsMap()) {
    for (auto element : node) absolutise(node.IsMap() ? element.second : YAML::Node(element), folder);
  }
}

class Walk {
 public:
  explicit Walk(fs::path scratch) : scratch_(std::move(scratch)) {}

  /// Breaks every key of `doc` not already broken in an earlier document of its kind: the keys its
  /// readers read as shipped, and those they read once another key is given: a word of a key
  /// that takes one of several (a basis named protection_softmin reads temperature, nearest
  /// neighbours read k), or an optional key the file leaves out, given as an empty map (a
  /// section of defaults, such as shape) or as 1 (a number, whose range is then known).
  void document(const Document& doc) {
    std::vector<Found> found;
    const std::vector<KeyLog::Key> shipped = read(doc, {});
    if (shipped.empty()) fail(doc.file.string() + ": does not load as shipped, or its reader logged no key");
    add(found, shipped, {});
    const YAML::Node root = YAML::LoadFile(doc.file.string());
    for (const KeyLog::Key& key : shipped) {
      for (const std::string& word : key.choices) add(found, read(doc, {{key.path, word}}), {{key.path, word}});
      if (!node_at_path(root, key.path).IsDefined() && !key.integer && !key.numbers && key.choices.empty())
        for (const char* given : {"{}", "1"}) add(found, read(doc, {{key.path, given}}), {{key.path, given}});
    }
    for (const Found& f : found) walk(doc, f.variant, f.key);
  }

  std::size_t keys() const { return keys_; }
  const std::set<std::string>& ranged() const { return ranged_; }
  std::size_t probes() const { return probes_; }
  const std::set<std::string>& walked() const { return walked_; }
  const std::vector<std::string>& failures() const { return failures_; }

 private:
  /// The keys the readers of `doc`'s own file read with `variant` applied (none when it does not load).
  std::vector<KeyLog::Key> read(const Document& doc, const Overrides& variant) {
    KeyLog log;
    try {
      load(doc, variant, {});
    } catch (const std::exception& e) {
      if (variant.empty()) fail(doc.file.string() + " does not load as shipped: " + e.what());
      return {};
    }
    std::vector<KeyLog::Key> keys;
    for (const KeyLog::Key& k : log.keys())
      if (k.file == doc.file.string()) keys.push_back(k);
    return keys;
  }

  /// A key and the overrides under which its reader reads it.
  struct Found {
    KeyLog::Key key;
    Overrides variant;
  };
  /// Adds keys not found before; of one found before, what this load learned of it.
  static void add(std::vector<Found>& found, const std::vector<KeyLog::Key>& keys, const Overrides& variant) {
    for (const KeyLog::Key& k : keys) {
      auto same = std::find_if(found.begin(), found.end(), [&](const Found& f) { return f.key.path == k.path; });
      if (same == found.end()) {
        found.push_back({k, variant});
        continue;
      }
      KeyLog::Key& known = same->key;
      known.integer |= k.integer;
      known.numbers |= k.numbers;
      known.list_size = std::max(known.list_size, k.list_size);
      if (known.choices.empty()) known.choices = k.choices;
      for (const ValueRange& r : k.ranges)
        if (std::none_of(known.ranges.begin(), known.ranges.end(), [&](const ValueRange& o) {
              return o.low == r.low && o.high == r.high && o.low_open == r.low_open && o.high_open == r.high_open;
            }))
          known.ranges.push_back(r);
    }
  }

  void walk(const Document& doc, const Overrides& variant, const KeyLog::Key& key) {
    if (!walked_.insert(doc.kind + " " + key.path).second) return;
    ++keys_;
    bool refused = false;
    for (const char* wrong_type : {"oops", "{oops: 1}"}) refused |= probe(doc, variant, key.path, wrong_type, false);
    if (!refused) fail(doc.file.string() + ": key '" + key.path + "' accepts both 'oops' and '{oops: 1}'");
    if (!key.ranges.empty()) ranged_.insert(doc.kind + " " + key.path);
    for (const ValueRange& range : key.ranges)
      for (const std::string& value : outside(range, key.integer))
        probe(doc, variant, key.path, key.numbers ? list_of(value, key.list_size) : value, true);
  }

  /// Values just outside each finite bound: the bound itself when open, the next value out when
  /// closed (the next integer for an integer key).
  static std::vector<std::string> outside(const ValueRange& r, bool integer) {
    auto text = [&](double bound, bool open, int direction) {
      if (integer) return std::to_string(static_cast<long long>(bound) + (open ? 0 : direction));
      return format_value(open ? bound : std::nextafter(bound, direction * std::numeric_limits<double>::infinity()));
    };
    std::vector<std::string> values;
    if (r.has_low()) values.push_back(text(r.low, r.low_open, -1));
    if (r.has_high()) values.push_back(text(r.high, r.high_open, +1));
    return values;
  }
  static std::string list_of(const std::string& value, std::size_t size) {
    std::string list = "[";
    for (std::size_t i = 0; i < std::max<std::size_t>(size, 1); ++i) list += (i ? ", " : "") + value;
    return list + "]";
  }

  /// Loads `file` (the document or a copy) with `variant` and `extra` as --set overrides.
  void load(const Document& doc, const Overrides& variant, const Overrides& extra, const fs::path& file = {}) {
    Overrides sets = variant;
    sets.insert(sets.end(), extra.begin(), extra.end());
    if (!doc.takes_overrides && !sets.empty()) {  // no --set reaches this file: apply them to a copy
      doc.load(copy(doc, sets), {});
      return;
    }
    doc.load(file.empty() ? doc.file : file, sets);
  }

  /// A copy of `doc` with `sets` written in, in a folder of its own under the scratch folder.
  fs::path copy(const Document& doc, const Overrides& sets, YAML::Node* written = nullptr) {
    YAML::Node root = YAML::LoadFile(doc.file.string());
    absolutise(root, doc.file.parent_path());
    for (const auto& [path, value] : sets) apply_yaml_override(root, path, value);
    YAML::Emitter out;
    out << root;
    const fs::path folder = scratch_ / std::to_string(++copies_);
    fs::create_directories(folder);
    const fs::path file = folder / doc.file.filename();
    std::ofstream(file) << out.c_str() << "\n";
    if (written) *written = YAML::Load(out.c_str());
    return file;
  }

  /// `value` at `path`, in a copy of the file and by --set, on top of `variant`. Returns whether
  /// it was refused; `must_refuse`: accepting it is a failure.
  bool probe(const Document& doc, const Overrides& variant, const std::string& path, const std::string& value,
             bool must_refuse) {
    std::string what = doc.file.string() + ": " + path + " = " + value;
    for (const auto& [k, v] : variant) what += " (with " + k + " = " + v + ")";
    // In a copy of the file: at the line of the key in the copy.
    Overrides sets = variant;
    sets.emplace_back(path, value);
    YAML::Node written;
    const fs::path file = copy(doc, sets, &written);
    bool refused = false;
    if (const std::optional<InputError> e = attempt([&] { doc.load(file, {}); })) {
      refused = true;
      if (named(*e, path, value, what)) {
        // The node of the field it names; of a missing key, the map that lacks it.
        std::string field = e->field();
        YAML::Node at = node_at_path(written, field);
        while (!at.IsDefined() && field.find_last_of(".[") != std::string::npos) {
          field.resize(field.find_last_of(".["));
          at = node_at_path(written, field);
        }
        const int line = at.IsDefined() ? at.Mark().line + 1 : 0;
        if (e->where().file != file.string() || e->where().line != line)
          fail(what + " (in the file): expected " + file.string() + ":" + std::to_string(line) + ", got " + e->what());
      }
    } else if (must_refuse) {
      fail(what + " (in the file) is accepted");
    }
    fs::remove_all(file.parent_path());
    if (!doc.takes_overrides) return refused;
    // By --set: at the override.
    if (const std::optional<InputError> e = attempt([&] { load(doc, variant, {{path, value}}); })) {
      refused = true;
      if (named(*e, path, value, what) && e->where().file != "--set " + path)
        fail(what + " (by --set): expected the override '--set " + path + "', got " + e->what());
    } else if (must_refuse) {
      fail(what + " (by --set) is accepted");
    }
    return refused;
  }

  template <class Load>
  std::optional<InputError> attempt(Load&& load_it) {
    ++probes_;
    try {
      load_it();
    } catch (const InputError& e) {
      return e;
    }
    return std::nullopt;
  }

  /// The error is about `path`, a key inside it, or (a check of which keys are given) the map
  /// holding it with a message that names it.
  bool named(const InputError& e, const std::string& path, const std::string& value, const std::string& what) {
    const std::string& f = e.field();
    auto inside = [](const std::string& outer, const std::string& inner) {
      return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
             (outer.empty() || inner[outer.size()] == '.' || inner[outer.size()] == '[');
    };
    const std::string leaf = path.substr(path.find_last_of(".]") == std::string::npos ? 0 : path.find_last_of(".]") + 1);
    if (f == path || inside(path, f) || (inside(f, path) && e.reason().find(leaf) != std::string::npos)) return true;
    // A name other keys refer to (a label): the error is at a reference, and quotes the new name.
    if (value == "oops" && std::string(e.what()).find("oops") != std::string::npos) return true;
    fail(what + ": the error names field '" + f + "': " + e.what());
    return false;
  }

  void fail(std::string problem) { failures_.push_back(std::move(problem)); }

  fs::path scratch_;
  std::set<std::string> walked_;
  std::vector<std::string> failures_;
  std::set<std::string> ranged_;
  std::size_t keys_ = 0, probes_ = 0, copies_ = 0;
};

}  // namespace located_errors_test

using namespace located_errors_test;

TEST_CASE("every key of every shipped config, broken, is named at its line or its --set override",
          "[experiment][errors]") {
  const fs::path scratch = fs::temp_directory_path() / ("formbench-located-" + std::to_string(::getpid()));
  fs::create_directories(scratch);
  const std::vector<Document> docs = shipped_documents();
  Walk walk(scratch);
  std::set<std::string> kinds_walked;
  for (const Document& doc : docs) {
    walk.document(doc);
    if (doc.kind == "method") kinds_walked.insert(YAML::LoadFile(doc.file.string())["kind"].as<std::string>());
  }
  fs::remove_all(scratch);
  for (const std::string& f : walk.failures()) FAIL_CHECK(f);
  std::printf("located errors: %zu documents, %zu keys (%zu with a range), %zu loads\n", docs.size(), walk.keys(),
              walk.ranged().size(), walk.probes());
  if (std::getenv("FORMBENCH_LIST_KEYS"))
    for (const std::string& key : walk.walked()) std::printf("  %s\n", key.c_str());
  // Every registered method kind has a shipped file, so every kind's keys are walked.
  for (const std::string& kind : method_kind_names()) CHECK(kinds_walked.count(kind) == 1);
  // The walk reached the field lists of every part (a sample of their keys, one per struct).
  for (const char* key :
       {"method planner.adam.learning_rate", "method planner.basis[1].neighbours.radius_m",
        "method planner.arena_margin_m", "method planner.basis[1].neighbours.k", "method planner.basis[0].temperature",
        "method shape.ring_radius_m", "method adaptive_weights.weight_lower_bound",
        "method adaptive_weights.forgetting_range", "method controller.gain_per_s", "method box.half_length_m",
        "method affine.follower_gain_per_s", "method barrier_certificate.safety_radius_m",
        "method fault_injection.throw_at_step", "experiment true_cost_parameters.tau_p", "experiment leader.gain",
        "experiment initial_perturbation.position_m", "experiment trials", "scene arena.x_min",
        "scene agents[0].pose", "claims bootstrap.level", "claims claims[0].parameters",
        "claims claims[0].parameters.baselines", "claims claims[2].parameters.others",
        "claims claims[5].parameters.reference", "claims claims[0].aspect", "paper tables methods"})
    CHECK(walk.walked().count(key) == 1);
  // Ranges reached: declared in field lists, given by hand to a reader, read only when given,
  // read only for one word of another key.
  for (const char* key : {"method planner.adam.beta1", "method adaptive_weights.forgetting_range",
                          "method planner.basis[1].neighbours.k", "method shape.ring_radius_m",
                          "experiment leader.lag_distance_m", "experiment true_cost_parameters.obstacle_radius_m",
                          "experiment seed", "claims bootstrap.level", "claims bootstrap.seed",
                          "claims bootstrap.resamples"})
    CHECK(walk.ranged().count(key) == 1);
}

TEST_CASE("a check across keys names them all and points at the one a --set gave, else at the first in the file",
          "[experiment][errors]") {
  const fs::path fp = kSource / "configs/methods/fp.yaml";  // basis[1]: protection, within_radius 0.5 m, cut 0.2 m
  auto error = [&](const fs::path& file, const Overrides& sets) -> InputError {
    try {
      (void)load_method_config(file.string(), sets);
    } catch (const InputError& e) {
      return e;
    }
    FAIL("no error for " << file << " with " << sets.size() << " overrides");
    throw;
  };
  // The cutoff must be below the radius: whichever of the two the command line gave ...
  const InputError by_radius = error(fp, {{"planner.basis[1].neighbours.radius_m", "0.1"}});
  CHECK(std::string(by_radius.what()) ==
        "--set planner.basis[1].neighbours.radius_m: field 'planner.basis[1].neighbours.radius_m': cutoff_width_m 0.2 "
        "must be below radius_m 0.1 (a hard cut makes the basis function discontinuous)");
  const InputError by_cutoff = error(fp, {{"planner.basis[1].neighbours.cutoff_width_m", "0.7"}});
  CHECK(by_cutoff.where().file == "--set planner.basis[1].neighbours.cutoff_width_m");
  CHECK(by_cutoff.field() == "planner.basis[1].neighbours.cutoff_width_m");
  // ... and in a file, the first of them it gives.
  const fs::path folder = fs::temp_directory_path() / ("formbench-across-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string text = slurp_text(fp);
  const std::string shipped = "radius_m: 0.5, cutoff_width_m: 0.2";
  REQUIRE(text.find(shipped) != std::string::npos);
  text.replace(text.find(shipped), shipped.size(), "radius_m: 0.5, cutoff_width_m: 0.6");
  std::ofstream(folder / "fp.yaml") << text;
  const InputError in_file = error(folder / "fp.yaml", {});
  CHECK(in_file.field() == "planner.basis[1].neighbours.cutoff_width_m");
  CHECK(in_file.where().line == 11);
  CHECK(in_file.reason().find("radius_m 0.5") != std::string::npos);
  fs::remove_all(folder);
  // A smooth min takes every agent: renaming the basis by --set points at the rename.
  const InputError renamed = error(fp, {{"planner.basis[1].name", "protection_softmin"}});
  CHECK(renamed.where().file == "--set planner.basis[1].name");
  CHECK(renamed.reason() == "name protection_softmin takes neighbours.kind all (it takes a smooth min over every "
                            "agent for every threat), got within_radius");
  const InputError rekinded = error(fp, {{"planner.basis[1].name", "protection_softmin"},
                                         {"planner.basis[1].neighbours.kind", "nearest"}});
  CHECK(rekinded.where().file == "--set planner.basis[1].neighbours.kind");
}
