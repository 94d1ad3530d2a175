#pragma once
// Field lists. A config struct declares its YAML keys once, next to its members:
//
//   template <class Archive> void serialize(Archive& a) {
//     a.field("gain_per_s", gain_per_s);
//     a.field("orientation", orientation);   // an enum: its name table (enum_names.hpp)
//     a.field("adam", adam);                 // a nested struct with its own serialize()
//   }
//
// (after Drake's Serialize(Archive*)). A numeric field may declare its range there too,
//
//     a.field("learning_rate", learning_rate, kPositive);   // formbench/core/value_range.hpp
//
// The same list reads YAML strictly (FieldReader: types, ranges, unknown keys, located errors; a
// struct's member initialisers are its defaults, and required_field has none), writes a struct as
// JSON (FieldWriter: the manifest's resolved config, every default that applied included, and
// the records formbench stores, which JsonFieldReader, json_fields.hpp, reads back) and checks the
// ranges of a struct built in code (check_fields, which validate() calls). A struct's validate()
// adds only the checks across fields, throwing FieldError with the keys.
#include <algorithm>
#include <array>
#include <climits>
#include <concepts>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "formbench/core/enum_names.hpp"
#include "formbench/core/field_error.hpp"
#include "formbench/core/schema_version.hpp"
#include "formbench/core/value_range.hpp"
#include "formbench/core/yaml_reader.hpp"

namespace formbench {

template <class T, class Archive>
concept Serializable = requires(T& t, Archive& a) { t.serialize(a); };

template <class T>
concept Validatable = requires(const T& t) { t.validate(); };

/// A field type that reads itself from YAML and writes itself as JSON (a free-form map such as
/// Ipopt's options): `read_field(reader, key)` keeps the current value as the default.
template <class T>
concept CustomField = requires(T& t, const T& c, YamlReader& r, const std::string& key) {
  t.read_field(r, key);
  { c.write_field() } -> std::convertible_to<nlohmann::json>;
};

/// Run `check` (a struct's validate(), or another check of what `reader` read), turning a
/// FieldError into an InputError at the key it names (YamlReader::fail(const FieldError&)) and any
/// other std::invalid_argument into one at `reader`'s section.
template <class Check>
  requires std::invocable<Check&>
void check_at(const YamlReader& reader, Check&& check) {
  try {
    check();
  } catch (const FieldError& e) {
    reader.fail(e);
  } catch (const std::invalid_argument& e) {
    reader.fail("", e.what());
  }
}

/// check_at() of `config.validate()`.
template <Validatable Config>
void validate_at(const Config& config, const YamlReader& reader) {
  check_at(reader, [&] { config.validate(); });
}

/// Reads a struct's fields from one YAML map, the struct's current values as defaults.
class FieldReader {
 public:
  explicit FieldReader(YamlReader& reader) : r_(reader) {}

  void field(const char* key, double& v) { v = r_.number(key, v); }
  void field(const char* key, int& v) { v = static_cast<int>(r_.integer(key, INT_MIN, INT_MAX, v)); }
  /// A number that must lie in `range`, checked where it is read.
  void field(const char* key, double& v, const ValueRange& range) {
    field(key, v);
    r_.check_range(key, v, range);
  }
  void field(const char* key, int& v, const ValueRange& range) {
    field(key, v);
    r_.check_range(key, v, range);
  }
  void field(const char* key, bool& v) { v = r_.boolean(key, v); }
  void field(const char* key, std::string& v) { v = r_.string(key, v); }
  void field(const char* key, std::uint64_t& v) {
    v = static_cast<std::uint64_t>(r_.integer(key, 0, LLONG_MAX, static_cast<long long>(std::min<std::uint64_t>(v, LLONG_MAX))));
  }
  /// An integer inside `range`, whose bounds are integers: checked exactly where it is read.
  void field(const char* key, std::uint64_t& v, const ValueRange& range) {
    const long long lo = range.has_low() ? static_cast<long long>(range.low) + (range.low_open ? 1 : 0) : 0;
    const long long hi = range.has_high() ? static_cast<long long>(range.high) - (range.high_open ? 1 : 0) : LLONG_MAX;
    v = static_cast<std::uint64_t>(
        r_.integer(key, lo, hi, static_cast<long long>(std::min<std::uint64_t>(v, static_cast<std::uint64_t>(hi)))));
  }
  void field(const char* key, std::vector<std::string>& v) { v = r_.strings(key, v); }
  /// A list of strings that may be left out (nullopt: not given; an empty list is given).
  void field(const char* key, std::optional<std::vector<std::string>>& v) {
    if (r_.has(key)) v = r_.strings(key);
  }
  /// Two numbers, each inside `each`.
  void field(const char* key, std::array<double, 2>& v, const ValueRange& each = {}) {
    const std::vector<double> read = r_.numbers(key, 2, std::vector<double>{v[0], v[1]}, each);
    v = {read[0], read[1]};
  }
  /// A string that must be one of `choices` (e.g. a registry's names).
  void field(const char* key, std::string& v, const std::vector<std::string>& choices) {
    v = r_.choice(key, choices, v.empty() ? std::nullopt : std::optional<std::string>(v));
  }
  /// A bool written in YAML as one of two words.
  void field(const char* key, bool& v, const char* true_name, const char* false_name) {
    v = r_.choice(key, {true_name, false_name}, v ? true_name : false_name) == true_name;
  }
  /// A list of numbers, or the word `absent_word` for "none given" (nullopt).
  void field(const char* key, std::optional<std::vector<double>>& v, const char* absent_word) {
    const YAML::Node n = r_.raw(key);
    if (!n.IsDefined() || n.IsNull() || (n.IsScalar() && n.Scalar() == absent_word)) {
      v.reset();
      return;
    }
    v = r_.numbers(key);
  }
  template <ChoiceEnum E>
  void field(const char* key, E& v) {
    v = *enum_from_string<E>(r_.choice(key, enum_names<E>(), std::string(to_string(v))));
  }
  /// An enum that may be left out (nullopt: not given).
  template <ChoiceEnum E>
  void field(const char* key, std::optional<E>& v) {
    if (r_.has(key)) v = *enum_from_string<E>(r_.choice(key, enum_names<E>()));
  }
  template <CustomField T>
  void field(const char* key, T& v) {
    v.read_field(r_, key);
  }
  /// A key the YAML must give (no default).
  void required_field(const char* key, bool& v) { v = r_.boolean(key); }
  void required_field(const char* key, std::string& v) { v = r_.string(key); }
  void required_field(const char* key, int& v) { v = static_cast<int>(r_.integer(key, INT_MIN, INT_MAX)); }
  void required_field(const char* key, std::uint64_t& v) { v = static_cast<std::uint64_t>(r_.integer(key, 0, LLONG_MAX)); }
  void required_field(const char* key, std::vector<std::string>& v) { v = r_.strings(key); }
  void required_field(const char* key, std::vector<double>& v) { v = r_.numbers(key); }
  void required_field(const char* key, double& v, const ValueRange& range) {
    v = r_.number(key);
    r_.check_range(key, v, range);
  }
  void required_field(const char* key, std::string& v, const std::vector<std::string>& choices) {
    v = r_.choice(key, choices);
  }
  /// A nested map the YAML must give.
  template <Serializable<FieldReader> T>
  void required_field(const char* key, T& v) {
    YamlReader child = r_.child(key);
    read_into(child, v);
  }
  /// A nested map, absent = defaults; validated when read.
  template <Serializable<FieldReader> T>
  void field(const char* key, T& v) {
    YamlReader child = r_.child(key, true);
    read_into(child, v);
  }
  /// A list of maps (required; the struct's validate() says whether it may be empty).
  template <Serializable<FieldReader> T>
  void field(const char* key, std::vector<T>& v) {
    std::vector<YamlReader> items = r_.children(key);
    v.clear();
    for (YamlReader& item : items) {
      T element;
      read_into(item, element);
      v.push_back(std::move(element));
    }
  }
  /// Fields of another struct written flat in this map.
  template <Serializable<FieldReader> T>
  void inline_fields(T& v) {
    v.serialize(*this);
  }
  YamlReader& reader() { return r_; }
  bool has(const char* key) const { return r_.has(key); }

  /// Read `v`'s fields from `reader`, validate, and reject keys that were never read.
  template <Serializable<FieldReader> T>
  static void read_into(YamlReader& reader, T& v) {
    FieldReader a(reader);
    v.serialize(a);
    if constexpr (Validatable<T>) validate_at(v, reader);
    reader.finish();
  }

 private:
  YamlReader& r_;
};

/// Writes a struct's fields into a JSON object (enums by name).
class FieldWriter {
 public:
  explicit FieldWriter(nlohmann::json& out) : j_(out) {}

  template <class T>
  void field(const char* key, T& v) {
    if constexpr (ChoiceEnum<T>) {
      j_[key] = to_string(v);
    } else if constexpr (CustomField<T>) {
      j_[key] = v.write_field();
    } else if constexpr (Serializable<T, FieldWriter>) {
      nlohmann::json sub = nlohmann::json::object();
      FieldWriter a(sub);
      v.serialize(a);
      j_[key] = std::move(sub);
    } else if constexpr (requires { v.begin(); v[0].serialize(std::declval<FieldWriter&>()); }) {
      nlohmann::json list = nlohmann::json::array();
      for (auto& element : v) list.push_back(to_json_fields(element));
      j_[key] = std::move(list);
    } else {
      j_[key] = v;
    }
  }
  template <class T>
  void field(const char* key, T& v, const ValueRange&) {
    field(key, v);
  }
  void field(const char* key, std::string& v, const std::vector<std::string>&) { j_[key] = v; }
  void field(const char* key, bool& v, const char* true_name, const char* false_name) {
    j_[key] = v ? true_name : false_name;
  }
  void field(const char* key, std::optional<std::vector<double>>& v, const char* absent_word) {
    j_[key] = v ? nlohmann::json(*v) : nlohmann::json(absent_word);
  }
  void field(const char* key, std::optional<std::vector<std::string>>& v) {
    j_[key] = v ? nlohmann::json(*v) : nlohmann::json(nullptr);
  }
  template <ChoiceEnum E>
  void field(const char* key, std::optional<E>& v) {
    j_[key] = v ? nlohmann::json(to_string(*v)) : nlohmann::json(nullptr);
  }
  template <class T>
  void required_field(const char* key, T& v) {
    field(key, v);
  }
  template <class T>
  void required_field(const char* key, T& v, const ValueRange&) {
    field(key, v);
  }
  void required_field(const char* key, std::string& v, const std::vector<std::string>&) { j_[key] = v; }
  /// A stored file's schema: always the version this formbench writes.
  void schema(const SchemaVersion& current, int /*oldest_major*/ = 1) { j_["schema"] = current.text(); }
  template <class T>
  void inline_fields(T& v) {
    v.serialize(*this);
  }
  /// Writing shows every field, optional ones included.
  bool has(const char*) const { return true; }

  template <class T>
  static nlohmann::json to_json_fields(T v) {
    nlohmann::json out = nlohmann::json::object();
    FieldWriter a(out);
    v.serialize(a);
    return out;
  }

 private:
  nlohmann::json& j_;
};

template <class T>
void check_fields(const T& v);

/// Checks a struct's field list on a struct built in code: every declared range, and each
/// nested struct by its own validate() (its FieldError's keys prefixed with the nested key).
/// Allocates nothing unless a check fails (hot paths validate their configs).
class FieldChecker {
 public:
  void field(const char* key, const double& v, const ValueRange& range) const { check_range(key, v, range); }
  void field(const char* key, const int& v, const ValueRange& range) const { check_range(key, v, range); }
  void field(const char* key, const std::uint64_t& v, const ValueRange& range) const {
    check_range(key, static_cast<double>(v), range);  // a bound of 2^53 or more is checked to a double's precision
  }
  void field(const char* key, const std::array<double, 2>& v, const ValueRange& each) const {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!each.contains(v[i])) throw FieldError(element(key, i), each.violation(v[i]));
  }
  /// A field without a range: a nested struct or list of structs is checked, anything else is
  /// whatever its type allows.
  template <class T>
  void field(const char* key, const T& v) const {
    if constexpr (Serializable<T, FieldChecker>) {
      try {
        check(v);
      } catch (const FieldError& e) {
        throw e.within(key);
      }
    } else if constexpr (requires { v.begin(); requires Serializable<std::remove_cvref_t<decltype(v[0])>, FieldChecker>; }) {
      for (std::size_t i = 0; i < v.size(); ++i) {
        try {
          check(v[i]);
        } catch (const FieldError& e) {
          throw e.within(element(key, i));
        }
      }
    }
  }
  void field(const char*, const std::string&, const std::vector<std::string>&) const {}
  void field(const char*, const bool&, const char*, const char*) const {}
  /// A required key is checked as an optional one.
  template <class T>
  void required_field(const char* key, const T& v) const {
    field(key, v);
  }
  template <class T>
  void required_field(const char* key, const T& v, const ValueRange& range) const {
    field(key, v, range);
  }
  void required_field(const char*, const std::string&, const std::vector<std::string>&) const {}
  template <class T>
  void inline_fields(const T& v) const {
    check(v);
  }
  /// Checking visits every field, optional ones included.
  bool has(const char*) const { return true; }

  /// `v.validate()` when it has one, else the ranges of its field list.
  template <class T>
  static void check(const T& v) {
    if constexpr (Validatable<T>) {
      v.validate();
    } else {
      check_fields(v);
    }
  }

 private:
  static std::string element(const char* key, std::size_t i) { return std::string(key) + "[" + std::to_string(i) + "]"; }
};

/// The ranges of `v`'s field list and its nested structs' validate(): what a validate() runs
/// before its own checks across fields. Throws FieldError naming the key.
template <class T>
void check_fields(const T& v) {
  FieldChecker checker;
  const_cast<T&>(v).serialize(checker);  // serialize() also reads, so it is not const; this archive only looks
}

}  // namespace formbench
