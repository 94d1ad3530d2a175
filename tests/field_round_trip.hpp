#pragma once
// A config struct read from YAML text by its field list and written back by the same list: the
// resolved values a manifest records, defaults included.
#include <nlohmann/json.hpp>
#include <string>
#include <yaml-cpp/yaml.h>

#include "formbench/core/fields.hpp"
#include "formbench/core/yaml_reader.hpp"

/// `text` (as the file `file`) read into `out`, then `out` as its field list writes it.
template <class Config>
nlohmann::json read_and_write_fields(const std::string& text, const std::string& file, Config& out) {
  formbench::YamlReader reader(YAML::Load(text), file);
  formbench::FieldReader::read_into(reader, out);
  return formbench::FieldWriter::to_json_fields(out);
}
