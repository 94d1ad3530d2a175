#include "formbench/core/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <system_error>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/printf_text.hpp"

namespace formbench {
namespace fs = std::filesystem;

std::size_t invalid_utf8_offset(std::string_view text) {
  const auto* s = reinterpret_cast<const unsigned char*>(text.data());
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = s[i];
    std::size_t len = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte (RFC 3629 table)
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = 2;
    else if (c == 0xE0) len = 3, lo = 0xA0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) len = 3;
    else if (c == 0xED) len = 3, hi = 0x9F;  // no UTF-16 surrogates
    else if (c == 0xF0) len = 4, lo = 0x90;
    else if (c >= 0xF1 && c <= 0xF3) len = 4;
    else if (c == 0xF4) len = 4, hi = 0x8F;  // nothing above U+10FFFF
    else return i;
    if (i + len > n) return i;
    for (std::size_t k = 1; k < len; ++k) {
      const unsigned b = s[i + k];
      if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return i;
    }
    i += len;
  }
  return std::string_view::npos;
}

SourceLocation source_location(const std::string& file, const YAML::Mark& mark) {
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::string unreadable_file_reason(const fs::path& file) {
  std::error_code ec;
  const auto status = fs::status(file, ec);
  if (ec || !fs::exists(status)) return "file does not exist";
  if (fs::is_directory(status)) return "is a directory, expected a YAML file";
  if (!fs::is_regular_file(status)) return "is not a regular file";
  return "";
}

namespace {

// Checks yaml-cpp lets through: keys that are not plain scalars, keys given twice (yaml-cpp keeps
// the first and drops the second silently), text that is not UTF-8 (nlohmann::json refuses to
// write it later, far from the input), and aliases: one naming a node that contains it makes a
// cycle (every later walk would never end), and aliases of aliases can expand exponentially.
class YamlTreeCheck {
 public:
  explicit YamlTreeCheck(std::string file) : file_(std::move(file)) {}

  /// Checks `node` and returns how many values it holds with every alias expanded.
  long check(const YAML::Node& node, const std::string& path) {
    switch (node.Type()) {
      case YAML::NodeType::Scalar:
        check_text(node, path);
        return 1;
      case YAML::NodeType::Sequence:
      case YAML::NodeType::Map:
        break;
      default:
        return 1;
    }
    for (const YAML::Node& a : ancestors_)
      if (a.is(node))
        throw InputError(source_location(file_, node.Mark()), path, "an alias refers to a node that contains it");
    // An aliased node is one node: walk it once (its mark, the anchor's place, identifies it).
    const bool marked = !node.Mark().is_null();
    if (marked)
      if (const auto it = expanded_.find(node.Mark().pos); it != expanded_.end()) return it->second;
    ancestors_.push_back(node);
    long total = 1;
    auto add = [&](long count, const YAML::Node& at, const std::string& where) {
      total += count;
      if (total > kMaxExpandedValues)
        throw InputError(source_location(file_, at.Mark()), where,
                         "holds more than " + std::to_string(kMaxExpandedValues) +
                             " values once its aliases are expanded");
    };
    if (node.IsSequence()) {
      std::size_t i = 0;
      for (const auto& element : node) {
        const std::string where = path + "[" + std::to_string(i++) + "]";
        add(check(element, where), element, where);
      }
    } else {
      std::map<std::string, YAML::Mark> seen;
      for (const auto& kv : node) {
        if (!kv.first.IsScalar())
          throw InputError(source_location(file_, kv.first.Mark()), path, "a key must be a plain name, not a list or map");
        check_text(kv.first, path);
        const std::string& key = kv.first.Scalar();
        const std::string field = path.empty() ? key : path + "." + key;
        if (const auto [it, fresh] = seen.emplace(key, kv.first.Mark()); !fresh)
          throw InputError(source_location(file_, kv.first.Mark()), field,
                           "duplicate key (first given at line " + std::to_string(it->second.line + 1) + ")");
        add(check(kv.second, field), kv.second, field);
      }
    }
    ancestors_.pop_back();
    if (marked) expanded_[node.Mark().pos] = total;
    return total;
  }

 private:
  static constexpr long kMaxExpandedValues = 1'000'000;

  void check_text(const YAML::Node& scalar, const std::string& field) const {
    const std::string& text = scalar.Scalar();
    if (const std::size_t at = invalid_utf8_offset(text); at != std::string_view::npos) {
      throw InputError(source_location(file_, scalar.Mark()), field,
                       "text is not valid UTF-8 (byte " + printf_text("0x%02X", static_cast<unsigned char>(text[at])) +
                           " at offset " + std::to_string(at) + ")");
    }
  }

  std::string file_;
  std::vector<YAML::Node> ancestors_;
  std::map<int, long> expanded_;  ///< values held by each container walked, by its mark's offset
};

}  // namespace

YAML::Node load_yaml_file(const fs::path& file) {
  const std::string name = file.string();
  if (const std::string why = unreadable_file_reason(file); !why.empty()) throw InputError({name}, "", why);
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (ec) throw InputError({name}, "", "cannot read file size: " + ec.message());
  if (size > kMaxInputFileBytes)
    throw InputError({name}, "", "file is " + std::to_string(size) + " bytes, larger than the " +
                                     std::to_string(kMaxInputFileBytes) + "-byte limit for inputs");
  // read_file: an OS error reading an input that exists is a ReadError (exit 4), not bad input.
  const std::string text = read_file(file);
  try {
    YAML::Node root = YAML::Load(text);
    if (!root.IsDefined() || root.IsNull()) throw InputError({name, 1, 1}, "", "file is empty");
    if (!root.IsMap()) throw InputError(source_location(name, root.Mark()), "", "top level must be a map of keys");
    YamlTreeCheck(name).check(root, "");
    return root;
  } catch (const YAML::Exception& e) {
    throw InputError(source_location(name, e.mark), "",
                     "YAML syntax error: " + e.msg);
  }
}

namespace {

/// One step of an override path: a map key, or a list element by index or by its `name` field.
struct PathStep {
  enum class Kind { kKey, kIndex, kName } kind = Kind::kKey;
  std::string key;        ///< the key, or the name inside [..]
  std::size_t index = 0;  ///< kIndex only
};

/// "planner.basis[protection].zeta_per_m2" -> key planner, key basis, name protection, key
/// zeta_per_m2. A selector holding only digits is an index.
std::vector<PathStep> parse_override_path(const std::string& path) {
  auto bad = [&](const std::string& why) -> void { throw InputError({}, path, "bad key path: " + why); };
  std::vector<PathStep> steps;
  std::size_t i = 0;
  while (true) {
    const std::size_t begin = i;
    while (i < path.size() && path[i] != '.' && path[i] != '[' && path[i] != ']') ++i;
    if (i == begin) bad(i < path.size() && path[i] == '[' ? "'[' must follow a key name" : "empty component");
    steps.push_back({PathStep::Kind::kKey, path.substr(begin, i - begin)});
    while (i < path.size() && path[i] == '[') {
      const std::size_t close = path.find(']', i + 1);
      if (close == std::string::npos) bad("'[' without a closing ']'");
      const std::string inside = path.substr(i + 1, close - i - 1);
      if (inside.empty()) bad("empty [] (expected [index] or [name])");
      if (inside.find('[') != std::string::npos) bad("'[' inside [..]");
      PathStep s{PathStep::Kind::kName, inside};
      if (inside.find_first_not_of("0123456789") == std::string::npos) {
        if (inside.size() > 9) bad("index " + inside + " is too large");
        s.kind = PathStep::Kind::kIndex;
        s.index = std::stoul(inside);
      }
      steps.push_back(s);
      i = close + 1;
    }
    if (i == path.size()) return steps;
    if (path[i] == ']') bad("']' without an opening '['");
    if (path[i] != '.') bad("expected '.' or '[' after ']'");
    ++i;  // the '.'
  }
}

std::string describe_kind(const YAML::Node& n) {
  if (n.IsSequence()) return "a list";
  if (n.IsMap()) return "a map";
  if (n.IsScalar()) return "a value ('" + n.Scalar() + "')";
  return "empty";
}

/// `path` with every [name] replaced by the index it names, checked against `root` without
/// changing it. Throws InputError for a selector on what is not a list, an index out of range or
/// a name no element (or more than one) has; the message lists what exists.
std::vector<PathStep> resolve_override_path(const YAML::Node& root, const std::string& path,
                                            std::vector<PathStep> steps) {
  YAML::Node cur = root;  // read only through `c`, a const reference: never inserts
  std::string at;         // the canonical path walked so far, for messages
  for (std::size_t k = 0; k < steps.size(); ++k) {
    PathStep& s = steps[k];
    const YAML::Node& c = cur;
    if (s.kind == PathStep::Kind::kKey) {
      if (c.IsDefined() && !c.IsNull() && !c.IsMap())
        throw InputError({}, path, "'" + at + "' is " + describe_kind(c) + ", not a map" +
                                       (c.IsSequence() ? ": select an element with [index] or [name]" : ""));
      at += (at.empty() ? "" : ".") + s.key;
      YAML::Node next;  // null: the key is absent and will be created
      if (c.IsMap()) {
        const YAML::Node found = c[s.key];
        if (found.IsDefined()) next.reset(found);
      }
      cur.reset(next);  // rebind the handle: assigning would write through to the document
      continue;
    }
    const std::string list = at;
    if (!c.IsDefined() || c.IsNull())
      throw InputError({}, path, "'" + list + "' is not set, so [" + s.key + "] selects nothing");
    if (!c.IsSequence())
      throw InputError({}, path, "'" + list + "' is " + describe_kind(c) + ", not a list, so [" + s.key +
                                     "] selects nothing");
    const std::size_t n = c.size();
    if (s.kind == PathStep::Kind::kIndex) {
      if (s.index >= n)
        throw InputError({}, path, "index " + std::to_string(s.index) + " is out of range: '" + list +
                                       "' has " + std::to_string(n) + " element(s)" +
                                       (n > 0 ? " (indices 0 to " + std::to_string(n - 1) + ")" : ""));
    } else {
      std::vector<std::size_t> matches;
      std::vector<std::string> names;
      for (std::size_t e = 0; e < n; ++e) {
        const YAML::Node& element = c[e];
        const bool named = element.IsMap() && element["name"].IsDefined() && element["name"].IsScalar();
        names.push_back(named ? element["name"].Scalar() : "[" + std::to_string(e) + "] has no name");
        if (named && element["name"].Scalar() == s.key) matches.push_back(e);
      }
      if (matches.empty())
        throw InputError({}, path, "no element of '" + list + "' is named '" + s.key + "' (elements: " +
                                       (names.empty() ? "none" : join(names)) + ")");
      if (matches.size() > 1)
        throw InputError({}, path, std::to_string(matches.size()) + " elements of '" + list + "' are named '" +
                                       s.key + "' (indices " + std::to_string(matches[0]) + " and " +
                                       std::to_string(matches[1]) + "): select one by index");
      s.kind = PathStep::Kind::kIndex;
      s.index = matches.front();
    }
    at += "[" + std::to_string(s.index) + "]";
    cur.reset(c[s.index]);
  }
  return steps;
}

std::string format_override_path(const std::vector<PathStep>& steps) {
  std::string out;
  for (const PathStep& s : steps) {
    if (s.kind == PathStep::Kind::kKey) out += (out.empty() ? "" : ".") + s.key;
    else out += "[" + std::to_string(s.index) + "]";
  }
  return out;
}

}  // namespace

std::string apply_yaml_override(YAML::Node root, const std::string& dotted_path,
                                const std::string& value_text) {
  if (dotted_path.empty()) throw InputError({}, "--set", "empty key path (expected key.path=value)");
  if (const std::size_t at = invalid_utf8_offset(dotted_path); at != std::string_view::npos)
    throw InputError({}, "--set", "key path is not valid UTF-8 (at byte offset " + std::to_string(at) + ")");
  std::vector<PathStep> steps = parse_override_path(dotted_path);
  if (const std::size_t at = invalid_utf8_offset(value_text); at != std::string_view::npos)
    throw InputError({}, dotted_path, "value is not valid UTF-8 (at byte offset " + std::to_string(at) + ")");
  YAML::Node value;
  try {
    value = YAML::Load(value_text);
  } catch (const YAML::Exception& e) {
    throw InputError({}, dotted_path, "value '" + value_text + "' is not valid YAML: " + e.msg);
  }
  try {
    YamlTreeCheck("--set " + dotted_path).check(value, dotted_path);
  } catch (const InputError& e) {
    throw InputError({}, e.field(), e.reason());  // no line: the value is on the command line
  }
  // Every check happens before the first change, so a refused override leaves `root` as it was.
  steps = resolve_override_path(root, dotted_path, std::move(steps));
  // yaml-cpp nodes are handles: walk with fresh handles so assignment never rebinds a parent.
  YAML::Node cur = root;
  for (std::size_t k = 0; k + 1 < steps.size(); ++k) {
    const PathStep& s = steps[k];
    if (s.kind == PathStep::Kind::kKey) {
      const YAML::Node& ccur = cur;
      if (!ccur[s.key].IsDefined() || ccur[s.key].IsNull()) cur[s.key] = YAML::Node(YAML::NodeType::Map);
      cur.reset(cur[s.key]);  // rebind the handle only, never assign through it
    } else {
      cur.reset(cur[s.index]);
    }
  }
  const PathStep& last = steps.back();
  if (last.kind == PathStep::Kind::kIndex) cur[last.index] = value;
  else cur[last.key] = value;
  return format_override_path(steps);
}

YamlReader::YamlReader(YAML::Node node, std::string file, std::string prefix,
                       std::shared_ptr<const std::set<std::string>> overridden)
    : node_(std::move(node)), file_(std::move(file)), prefix_(std::move(prefix)), overridden_(std::move(overridden)) {
  if (node_.IsDefined() && !node_.IsNull() && !node_.IsMap())
    fail("", "expected a map of keys");
}

std::string YamlReader::path(const std::string& key) const {
  if (key.empty()) return prefix_;
  return prefix_.empty() ? key : prefix_ + "." + key;
}

const std::string* YamlReader::override_of(const std::string& full) const {
  if (!overridden_) return nullptr;
  const std::string* best = nullptr;
  for (const std::string& o : *overridden_) {
    const bool holds = full.size() == o.size() ||
                       (full.size() > o.size() && (full[o.size()] == '.' || full[o.size()] == '['));
    if (holds && full.compare(0, o.size(), o) == 0 && (!best || o.size() > best->size())) best = &o;
  }
  return best;
}

YAML::Node node_at_path(const YAML::Node& root, const std::string& relative) {
  // Never reassign a YAML::Node: operator= writes through to the referenced node; reset() rebinds.
  YAML::Node cur;
  cur.reset(root);
  std::size_t i = 0;
  while (i < relative.size()) {
    const YAML::Node& at = cur;  // const access: never inserts a key
    if (relative[i] == '.') {
      ++i;
    } else if (relative[i] == '[') {
      const std::size_t close = relative.find(']', i);
      if (close == std::string::npos || !at.IsSequence()) return YAML::Node(YAML::NodeType::Undefined);
      const std::size_t index = std::strtoul(relative.c_str() + i + 1, nullptr, 10);
      if (index >= at.size()) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(at[index]);
      i = close + 1;
    } else {
      const std::size_t end = std::min(relative.find_first_of(".[", i), relative.size());
      const std::string key = relative.substr(i, end - i);
      if (!at.IsMap() || !at[key].IsDefined()) return YAML::Node(YAML::NodeType::Undefined);
      cur.reset(at[key]);
      i = end;
    }
  }
  return cur;
}

SourceLocation YamlReader::location(const std::string& key) const {
  if (const std::string* o = override_of(path(key))) return {"--set " + *o, 0, 0};
  const YAML::Node at = key.empty() ? YAML::Node(YAML::NodeType::Undefined) : find(key);
  return source_location(file_, at.IsDefined() ? at.Mark() : node_.Mark());
}

void YamlReader::fail(const std::string& key, const std::string& reason) const {
  throw InputError(location(key), path(key), reason);
}

void YamlReader::fail(const FieldError& error) const {
  const std::vector<std::string>& keys = error.keys();
  for (const std::string& key : keys)
    if (override_of(path(key))) fail(key, error.reason());
  for (const std::string& key : keys)
    if (find(key).IsDefined()) fail(key, error.reason());
  fail(keys.empty() ? std::string() : keys.front(), error.reason());
}

bool YamlReader::has(const std::string& key) const {
  if (KeyLog* log = KeyLog::active()) log->at(file_, path(key));  // an optional key is a key
  const YAML::Node& map = node_;
  return map.IsMap() && map[key].IsDefined() && !map[key].IsNull();
}

bool YamlReader::has_map(const std::string& key) const {
  if (KeyLog* log = KeyLog::active()) log->at(file_, path(key));
  const YAML::Node& map = node_;
  return map.IsMap() && map[key].IsDefined() && map[key].IsMap();
}

YAML::Node YamlReader::get(const std::string& key) {
  used_.insert(key);
  if (KeyLog* log = KeyLog::active()) log->at(file_, path(key));
  if (!node_.IsMap()) return YAML::Node();
  const YAML::Node& map = node_;  // const access: never inserts the key
  YAML::Node n = map[key];
  if (n.IsDefined() && n.IsNull()) return YAML::Node();  // `key:` with nothing = absent
  return n;
}

namespace {
bool parse_double(const std::string& s, double& out) {
  if (s.empty()) return false;
  std::string t = s;
  // YAML spellings of non-finite values: parse them so we can say "must be finite".
  if (t == ".nan" || t == ".NaN" || t == ".NAN" || t == "nan" || t == "NaN") { out = NAN; return true; }
  if (t == ".inf" || t == ".Inf" || t == "+.inf" || t == "inf") { out = INFINITY; return true; }
  if (t == "-.inf" || t == "-.Inf" || t == "-inf") { out = -INFINITY; return true; }
  char* end = nullptr;
  errno = 0;
  out = std::strtod(t.c_str(), &end);
  return end && *end == '\0';
}
}  // namespace

double YamlReader::number(const std::string& key, std::optional<double> fallback) {
  YAML::Node n = get(key);
  double v = 0;
  if (!n.IsDefined()) {
    if (!fallback) fail(key, "missing required number");
    v = *fallback;
  } else {
    if (!n.IsScalar()) fail(key, "expected a number");
    if (!parse_double(n.Scalar(), v)) fail(key, "expected a number, got '" + n.Scalar() + "'");
    if (!std::isfinite(v)) fail(key, "must be a finite number, got '" + n.Scalar() + "'");
  }
  return v;
}

double YamlReader::number_in(const std::string& key, double lo, double hi,
                             std::optional<double> fallback) {
  const double v = number(key, fallback);
  check_range(key, v, ValueRange::between(lo, hi));
  return v;
}

void YamlReader::check_range(const std::string& key, double value, const ValueRange& range) {
  if (KeyLog* log = KeyLog::active()) log->at(file_, path(key)).ranges.push_back(range);
  if (!range.contains(value)) fail(key, range.violation(value));
}

long long YamlReader::integer(const std::string& key, long long lo, long long hi,
                              std::optional<long long> fallback) {
  YAML::Node n = get(key);
  long long v = 0;
  if (!n.IsDefined()) {
    if (!fallback) fail(key, "missing required integer");
    v = *fallback;
  } else {
    if (!n.IsScalar()) fail(key, "expected an integer");
    const std::string& s = n.Scalar();
    char* end = nullptr;
    errno = 0;
    v = std::strtoll(s.c_str(), &end, 10);
    if (s.empty() || !end || *end != '\0' || errno == ERANGE)
      fail(key, "expected an integer, got '" + s + "'");
  }
  if (KeyLog* log = KeyLog::active()) {
    KeyLog::Key& logged = log->at(file_, path(key));
    logged.integer = true;
    logged.ranges.push_back(ValueRange::between(static_cast<double>(lo), static_cast<double>(hi)));
  }
  if (v < lo || v > hi)
    fail(key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  return v;
}

bool YamlReader::boolean(const std::string& key, std::optional<bool> fallback) {
  YAML::Node n = get(key);
  bool v = false;
  if (!n.IsDefined()) {
    if (!fallback) fail(key, "missing required boolean");
    v = *fallback;
  } else {
    const std::string s = n.IsScalar() ? n.Scalar() : "";
    if (s == "true" || s == "True" || s == "yes" || s == "on") v = true;
    else if (s == "false" || s == "False" || s == "no" || s == "off") v = false;
    else fail(key, "expected true or false, got '" + s + "'");
  }
  return v;
}

std::string YamlReader::string(const std::string& key, std::optional<std::string> fallback) {
  YAML::Node n = get(key);
  std::string v;
  if (!n.IsDefined()) {
    if (!fallback) fail(key, "missing required string");
    v = *fallback;
  } else {
    if (!n.IsScalar()) fail(key, "expected a string");
    v = n.Scalar();
  }
  return v;
}

std::string YamlReader::choice(const std::string& key, const std::vector<std::string>& choices,
                               std::optional<std::string> fallback) {
  if (KeyLog* log = KeyLog::active()) log->at(file_, path(key)).choices = choices;
  const std::string v = string(key, fallback);
  for (const auto& c : choices)
    if (c == v) return v;
  fail(key, "unknown value '" + v + "' (known: " + join(choices) + ")");
}

std::optional<YAML::Node> YamlReader::list_at(const std::string& key, const char* what, bool has_fallback) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!has_fallback) fail(key, std::string("missing required list of ") + what);
    return std::nullopt;
  }
  if (!n.IsSequence()) fail(key, std::string("expected a list of ") + what);
  return n;
}

std::vector<double> YamlReader::numbers(const std::string& key, std::size_t size,
                                        std::optional<std::vector<double>> fallback, const ValueRange& each) {
  if (KeyLog* log = KeyLog::active()) {
    KeyLog::Key& logged = log->at(file_, path(key));
    logged.numbers = true;
    logged.list_size = size;
    if (each.has_low() || each.has_high()) logged.ranges.push_back(each);
  }
  std::vector<double> v;
  if (const std::optional<YAML::Node> list = list_at(key, "numbers", fallback.has_value()); !list) {
    v = *fallback;
  } else {
    const YAML::Node& n = *list;
    for (std::size_t i = 0; i < n.size(); ++i) {
      const YAML::Node e = n[i];
      double d = 0;
      const std::string field = path(key) + "[" + std::to_string(i) + "]";
      const SourceLocation loc = source_location(file_, e.Mark());
      if (!e.IsScalar() || !parse_double(e.Scalar(), d))
        throw InputError(loc, field, "expected a number");
      if (!std::isfinite(d)) throw InputError(loc, field, "must be a finite number");
      v.push_back(d);
    }
  }
  if (size != 0 && v.size() != size)
    fail(key, "expected " + std::to_string(size) + " numbers, got " + std::to_string(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!each.contains(v[i])) fail(key + "[" + std::to_string(i) + "]", each.violation(v[i]));
  return v;
}

std::vector<std::string> YamlReader::strings(const std::string& key,
                                             std::optional<std::vector<std::string>> fallback) {
  std::vector<std::string> v;
  if (const std::optional<YAML::Node> list = list_at(key, "strings", fallback.has_value()); !list) {
    v = *fallback;
  } else {
    const YAML::Node& n = *list;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar())
        throw InputError(source_location(file_, n[i].Mark()),
                         path(key) + "[" + std::to_string(i) + "]", "expected a string");
      v.push_back(n[i].Scalar());
    }
  }
  return v;
}

YamlReader YamlReader::child(const std::string& key, bool optional) {
  const YAML::Node n = get(key);
  if (!n.IsDefined()) {
    if (!optional) fail(key, "missing required section");
    // A fresh empty map (never assign through `n`: it may be a zombie handle).
    return YamlReader(YAML::Node(YAML::NodeType::Map), file_, path(key), overridden_);
  }
  if (!n.IsMap()) fail(key, "expected a map of keys");
  return YamlReader(n, file_, path(key), overridden_);
}

std::vector<YamlReader> YamlReader::children(const std::string& key) {
  YAML::Node n = get(key);
  if (!n.IsDefined()) fail(key, "missing required list");
  if (!n.IsSequence()) fail(key, "expected a list");
  std::vector<YamlReader> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = path(key) + "[" + std::to_string(i) + "]";
    if (!n[i].IsMap())
      throw InputError(source_location(file_, n[i].Mark()), p,
                       "expected a map of keys");
    out.push_back(YamlReader(n[i], file_, p, overridden_));
  }
  return out;
}

YAML::Node YamlReader::raw(const std::string& key) {
  return get(key);
}

void YamlReader::finish() {
  if (!node_.IsMap()) return;
  for (const auto& kv : node_) {
    if (!kv.first.IsScalar()) fail("", "a key must be a plain name, not a list or map");
    const std::string key = kv.first.Scalar();
    if (used_.count(key)) continue;
    const std::string known = join(used_);
    SourceLocation loc = source_location(file_, kv.first.Mark());
    if (const std::string* o = override_of(path(key))) loc = {"--set " + *o, 0, 0};
    throw InputError(loc, path(key), "unknown key (known keys here: " + known + ")");
  }
}

namespace {
thread_local KeyLog* active_key_log = nullptr;
}  // namespace

KeyLog::KeyLog() : previous_(active_key_log) { active_key_log = this; }
KeyLog::~KeyLog() { active_key_log = previous_; }
KeyLog* KeyLog::active() { return active_key_log; }

KeyLog::Key& KeyLog::at(const std::string& file, const std::string& path) {
  for (Key& k : keys_)
    if (k.path == path && k.file == file) return k;
  Key key;
  key.file = file;
  key.path = path;
  keys_.push_back(std::move(key));
  return keys_.back();
}

nlohmann::json yaml_to_json(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return nullptr;
    case YAML::NodeType::Scalar: {
      const std::string& s = node.Scalar();
      if (s == "true") return true;
      if (s == "false") return false;
      char* end = nullptr;
      const long long i = std::strtoll(s.c_str(), &end, 10);
      if (!s.empty() && end && *end == '\0') return i;
      const double d = std::strtod(s.c_str(), &end);
      if (!s.empty() && end && *end == '\0' && std::isfinite(d)) return d;
      return s;
    }
    case YAML::NodeType::Sequence: {
      nlohmann::json a = nlohmann::json::array();
      for (const auto& e : node) a.push_back(yaml_to_json(e));
      return a;
    }
    case YAML::NodeType::Map: {
      nlohmann::json o = nlohmann::json::object();
      for (const auto& kv : node) o[kv.first.as<std::string>()] = yaml_to_json(kv.second);
      return o;
    }
  }
  return nullptr;
}

}  // namespace formbench
