#pragma once
// YamlReader: strict, located reading of YAML config files.
// Every value read is checked (type, finiteness, range); the resolved config is written from the
// structs read (FieldWriter, fields.hpp). finish() rejects unknown keys: a typo must never
// silently fall back to a default.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "formbench/core/field_error.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/value_range.hpp"

namespace formbench {

/// Largest config or scene file we read; anything bigger is a mistake, not a config.
inline constexpr std::uintmax_t kMaxInputFileBytes = 4u << 20;

/// Parse a YAML file. Throws InputError naming the file (and line) on a missing file, a
/// directory, an oversized file, a syntax error, a key given twice in one map, a key that is a
/// list or map, or text that is not UTF-8.
YAML::Node load_yaml_file(const std::filesystem::path& file);

/// Where `mark` points in `file`, 1-based; line and column 0 for a node with no place in a file
/// (one made by an override).
SourceLocation source_location(const std::string& file, const YAML::Mark& mark);

/// Why `file` cannot be read as an input ("file does not exist", "is a directory, expected a YAML
/// file", "is not a regular file"), or "" when it is a regular file.
std::string unreadable_file_reason(const std::filesystem::path& file);

/// Byte offset of the first byte of `text` that is not well-formed UTF-8 (RFC 3629: no overlong
/// forms, surrogates or code points above U+10FFFF), or npos when all of it is.
std::size_t invalid_utf8_offset(std::string_view text);

/// Set `dotted.path` in `root` to the YAML value parsed from `value_text`. A component may select
/// list elements: `key[2]` by index, `key[name]` by the element's `name` field
/// (`planner.basis[protection].zeta_per_m2`). Missing intermediate maps are created; list elements
/// never are. Returns the path with every selector as an index (`planner.basis[1].zeta_per_m2`),
/// the form YamlReader::path() gives, for the `overridden` set. Throws InputError, leaving `root`
/// unchanged, on a malformed path, a path through a non-map, a selector on a non-list, an index
/// out of range or a name that no element (or several) has; the message lists what exists.
std::string apply_yaml_override(YAML::Node root, const std::string& dotted_path,
                                const std::string& value_text);

/// The node at `path` ("a.b[2].c") below `root`, or an undefined node (never inserts a key).
YAML::Node node_at_path(const YAML::Node& root, const std::string& path);

class YamlReader {
 public:
  /// `file` names the source in errors; `prefix` is the dotted path of `node` in the document.
  /// `overridden` holds the paths apply_yaml_override returned: an error at one of them, or
  /// inside one (a whole map or list element given by --set), points at the override.
  YamlReader(YAML::Node node, std::string file, std::string prefix = "",
             std::shared_ptr<const std::set<std::string>> overridden = nullptr);

  bool has(const std::string& key) const;
  /// Whether `key` holds a map (a field that takes a scalar or a map, such as a claim's holds_if).
  bool has_map(const std::string& key) const;

  double number(const std::string& key, std::optional<double> fallback = std::nullopt);
  /// number() that must lie in [lo, hi].
  double number_in(const std::string& key, double lo, double hi,
                   std::optional<double> fallback = std::nullopt);
  /// Fails at `key` when `value` (read from it) lies outside `range`: a field list's range.
  void check_range(const std::string& key, double value, const ValueRange& range);
  long long integer(const std::string& key, long long lo, long long hi,
                    std::optional<long long> fallback = std::nullopt);
  bool boolean(const std::string& key, std::optional<bool> fallback = std::nullopt);
  std::string string(const std::string& key, std::optional<std::string> fallback = std::nullopt);
  /// A string that must be one of `choices`.
  std::string choice(const std::string& key, const std::vector<std::string>& choices,
                     std::optional<std::string> fallback = std::nullopt);
  /// A fixed-length list of finite numbers (size 0 = any length), each inside `each`.
  std::vector<double> numbers(const std::string& key, std::size_t size = 0,
                              std::optional<std::vector<double>> fallback = std::nullopt,
                              const ValueRange& each = {});
  std::vector<std::string> strings(const std::string& key,
                                   std::optional<std::vector<std::string>> fallback = std::nullopt);

  /// A nested map. When absent and `optional`, returns a reader over an empty map so defaults apply.
  YamlReader child(const std::string& key, bool optional = false);
  /// A sequence of maps.
  std::vector<YamlReader> children(const std::string& key);
  /// Element `index` of a sequence this reader wraps (used by children()).
  /// Raw access for free-form content (a field type that reads itself, fields.hpp).
  YAML::Node raw(const std::string& key);

  /// Throws InputError for the first key that was never read.
  void finish();

  /// Throws InputError located at `key` (or at this node when the key is absent). `key` may be
  /// a path below this node ("adam.beta1", "basis[2].zeta_per_m2").
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;
  /// A struct's validate() error, located at the first of its keys a --set override gave (that
  /// is what the user has to change), else at the first this node's document gives, else here.
  [[noreturn]] void fail(const FieldError& error) const;
  /// The location of `key` (a path below this node, as for fail()), or of this node.
  SourceLocation location(const std::string& key = "") const;
  std::string path(const std::string& key) const;
  const std::string& file() const { return file_; }

 private:
  YAML::Node get(const std::string& key);
  /// The node at `relative` ("a.b[2].c") below this one, or an undefined node.
  YAML::Node find(const std::string& relative) const { return node_at_path(node_, relative); }
  /// The list at `key`; nullopt when it is absent and the caller has a fallback. Fails naming
  /// `what` ("numbers") when it is required and absent, or not a list.
  std::optional<YAML::Node> list_at(const std::string& key, const char* what, bool has_fallback);
  /// The override that set `full_path` or a map or list element holding it, or nullptr.
  const std::string* override_of(const std::string& full_path) const;

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::shared_ptr<const std::set<std::string>> overridden_;
  std::set<std::string> used_;
};

/// Every key the YamlReaders of this thread read, or asked whether it is given, while a KeyLog is
/// alive: its document, its path, what it takes and the ranges checked on it. The test that breaks
/// every key of every shipped config one at a time (tests/experiment/located_errors_test.cpp)
/// learns from it what there is to break; while no log is alive, reading records nothing.
class KeyLog {
 public:
  struct Key {
    std::string file;                ///< the document, as its reader names it in errors
    std::string path;                ///< as errors write it: "planner.basis[1].zeta_per_m2"
    std::vector<ValueRange> ranges;  ///< checked on the value (on each element of a list)
    bool integer = false;            ///< read as an integer
    bool numbers = false;            ///< read as a list of numbers ...
    std::size_t list_size = 0;       ///< ... of this size; 0 = any
    std::vector<std::string> choices;  ///< read as one of these words
  };
  /// Becomes this thread's log until destroyed (then the one before it is again).
  KeyLog();
  ~KeyLog();
  KeyLog(const KeyLog&) = delete;
  KeyLog& operator=(const KeyLog&) = delete;

  /// Keys in the order first read, each once per document.
  const std::vector<Key>& keys() const { return keys_; }
  /// This thread's log, or nullptr.
  static KeyLog* active();
  /// The entry of `path` in `file`, added when new.
  Key& at(const std::string& file, const std::string& path);

 private:
  std::vector<Key> keys_;
  KeyLog* previous_;
};

/// Convert a YAML node to JSON (scalars become numbers/bools where they parse as such).
nlohmann::json yaml_to_json(const YAML::Node& node);

}  // namespace formbench
