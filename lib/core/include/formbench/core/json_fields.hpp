#pragma once
// JsonFieldReader: the read side of a stored record's field list (fields.hpp), from the JSON
// formbench wrote (a run record, a manifest, a timing file). FieldWriter writes the same list, so
// read(write(x)) == x. A key the list does not name is ignored: a newer minor version of the
// schema may add one (schema_version.hpp). A missing key keeps the member's initialiser unless the
// list says required_field; a value of the wrong type, and a struct's validate(), throw InputError
// naming the file and the field.
#include <cstdint>
#include <limits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "formbench/core/fields.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/join.hpp"
#include "formbench/core/schema_version.hpp"

namespace formbench {

class JsonFieldReader {
 public:
  /// `file` names the source in errors; `prefix` is the dotted path of `object` in it.
  JsonFieldReader(const nlohmann::json& object, std::string file, std::string prefix = "")
      : j_(object), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!j_.is_object()) fail("", "expected a JSON object");
  }

  void field(const char* key, std::string& v) {
    if (const nlohmann::json* x = find(key)) v = expect(key, x->is_string(), "a string", *x).get<std::string>();
  }
  void field(const char* key, bool& v) {
    if (const nlohmann::json* x = find(key)) v = expect(key, x->is_boolean(), "true or false", *x).get<bool>();
  }
  void field(const char* key, double& v) {
    if (const nlohmann::json* x = find(key)) v = expect(key, x->is_number(), "a number", *x).get<double>();
  }
  void field(const char* key, int& v) { v = static_cast<int>(integer(key, v, INT32_MIN, INT32_MAX)); }
  void field(const char* key, long& v) { v = integer(key, v, std::numeric_limits<long>::min(), std::numeric_limits<long>::max()); }
  void field(const char* key, unsigned long& v) {
    if (const nlohmann::json* x = find(key))
      v = expect(key, x->is_number_unsigned(), "a non-negative integer", *x).get<unsigned long>();
  }
  template <ChoiceEnum E>
  void field(const char* key, E& v) {
    std::string name = to_string(v);
    field(key, name);
    const std::optional<E> value = enum_from_string<E>(name);
    if (!value) fail(key, "unknown value '" + name + "' (known: " + join(enum_names<E>()) + ")");
    v = *value;
  }
  /// A nested object, validated when read.
  template <Serializable<JsonFieldReader> T>
  void field(const char* key, T& v) {
    if (const nlohmann::json* x = find(key)) {
      expect(key, x->is_object(), "an object", *x);
      read_into(*x, file_, path(key), v);
    }
  }
  /// A list of objects.
  template <Serializable<JsonFieldReader> T>
  void field(const char* key, std::vector<T>& v) {
    const nlohmann::json* x = find(key);
    if (!x) return;
    expect(key, x->is_array(), "a list", *x);
    v.clear();
    for (std::size_t i = 0; i < x->size(); ++i) {
      T element;
      read_into((*x)[i], file_, path(key) + "[" + std::to_string(i) + "]", element);
      v.push_back(std::move(element));
    }
  }
  /// Anything else nlohmann converts (lists and maps of numbers or strings, types with from_json).
  template <class T>
  void field(const char* key, T& v) {
    const nlohmann::json* x = find(key);
    if (!x) return;
    try {
      v = x->get<T>();
    } catch (const std::exception& e) {
      fail(key, std::string("malformed value: ") + e.what());
    }
  }
  template <class T>
  void required_field(const char* key, T& v) {
    if (!find(key)) fail(key, "missing");
    field(key, v);
  }
  /// The file's `schema`: absent (a file older than the field) or a version `current` reads.
  void schema(const SchemaVersion& current, int oldest_major = 1) {
    const nlohmann::json* x = find("schema");
    if (!x) return;
    expect("schema", x->is_string(), "a string", *x);
    if (const std::string problem = schema_problem(x->get<std::string>(), current, oldest_major); !problem.empty())
      fail("schema", problem);
  }
  template <class T>
  void inline_fields(T& v) {
    v.serialize(*this);
  }
  bool has(const char* key) const { return find(key) != nullptr; }

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const {
    throw InputError({file_}, path(key), reason);
  }

  /// Read `v`'s fields from `object` and validate it (its std::invalid_argument becomes an
  /// InputError naming `file`).
  template <class T>
  static void read_into(const nlohmann::json& object, const std::string& file, const std::string& prefix, T& v) {
    JsonFieldReader a(object, file, prefix);
    v.serialize(a);
    if constexpr (Validatable<T>) {
      try {
        v.validate();
      } catch (const std::invalid_argument& e) {
        a.fail("", e.what());
      }
    }
  }

 private:
  const nlohmann::json* find(const char* key) const {
    const auto it = j_.find(key);
    return it == j_.end() || it->is_null() ? nullptr : &*it;
  }
  const nlohmann::json& expect(const char* key, bool ok, const char* what, const nlohmann::json& x) const {
    if (!ok) fail(key, std::string("expected ") + what + ", got " + x.dump());
    return x;
  }
  long integer(const char* key, long fallback, long lo, long hi) const {
    const nlohmann::json* x = find(key);
    if (!x) return fallback;
    expect(key, x->is_number_integer(), "an integer", *x);
    if (x->is_number_unsigned() ? x->get<unsigned long>() > static_cast<unsigned long>(hi)
                                : x->get<long>() < lo || x->get<long>() > hi)
      fail(key, "integer out of range, got " + x->dump());
    return x->get<long>();
  }
  std::string path(const std::string& key) const {
    if (key.empty()) return prefix_;
    return prefix_.empty() ? key : prefix_ + "." + key;
  }

  const nlohmann::json& j_;
  std::string file_;
  std::string prefix_;
};

}  // namespace formbench
