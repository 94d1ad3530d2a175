#pragma once
// The tests of a config's validate(): one bad value each, written as a line that names the field,
// the value and the message expected, rather than a set, a check and a reset per case.
#include <exception>
#include <string>

/// `Config`'s defaults with `member` set to `value`.
template <class Config, class Member, class Value>
Config defaults_with(Member Config::*member, const Value& value) {
  Config config;
  config.*member = value;
  return config;
}

/// What `config.validate()` throws, or "" when it passes.
template <class Config>
std::string validation_message(const Config& config) {
  try {
    config.validate();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}
