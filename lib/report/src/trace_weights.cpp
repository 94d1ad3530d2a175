#include "formbench/report/trace_weights.hpp"

#include <algorithm>
#include <charconv>
#include <string_view>

#include "formbench/core/input_error.hpp"

namespace formbench {
namespace {

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    cells.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

std::vector<std::string_view> lines_of(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    start = end + 1;
  }
  return lines;
}

}  // namespace

WeightTrace weights_from_trace_csv(const std::string& csv, const std::string& file, int max_points) {
  WeightTrace t;
  t.file = file;
  const std::vector<std::string_view> lines = lines_of(csv);
  if (lines.empty()) throw InputError({file, 1, 1}, "", "empty trace: expected a header line");
  const std::vector<std::string_view> header = split_commas(lines[0]);
  int time_column = -1;
  std::vector<int> weight_columns;
  for (std::size_t c = 0; c < header.size(); ++c) {
    if (header[c] == "time_s") time_column = static_cast<int>(c);
    // w0, w1, ...: in order of k, as the trace writes them.
    if (header[c].size() > 1 && header[c][0] == 'w' &&
        header[c].find_first_not_of("0123456789", 1) == std::string_view::npos &&
        header[c].substr(1) == std::to_string(weight_columns.size()))
      weight_columns.push_back(static_cast<int>(c));
  }
  if (time_column < 0) throw InputError({file, 1, 1}, "time_s", "no time_s column: not a formbench trace");
  t.steps = 0;
  for (std::size_t l = 1; l < lines.size(); ++l)
    if (!lines[l].empty()) ++t.steps;
  t.stride = std::max(1, (t.steps + max_points - 1) / std::max(1, max_points));
  t.weights.assign(weight_columns.size(), {});
  bool any_weight = false;
  int empty_line = 0;  // a row whose weights are empty (all of them are, for FS or AF)
  int row = 0;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    if (lines[l].empty()) continue;
    const bool keep = row % t.stride == 0 || row == t.steps - 1;
    ++row;
    const std::vector<std::string_view> cells = split_commas(lines[l]);
    if (cells.size() != header.size())
      throw InputError({file, static_cast<int>(l + 1), 1}, "",
                       "row has " + std::to_string(cells.size()) + " cells, the header " + std::to_string(header.size()));
    if (!keep) continue;
    auto number = [&](int c) {
      const std::string_view cell = cells[c];
      double v = 0;
      const auto [end, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), v);
      if (ec != std::errc() || end != cell.data() + cell.size())
        throw InputError({file, static_cast<int>(l + 1), 0}, std::string(header[c]),
                         "'" + std::string(cell) + "' is not a number");
      return v;
    };
    t.time_s.push_back(number(time_column));
    for (std::size_t k = 0; k < weight_columns.size(); ++k) {
      if (cells[weight_columns[k]].empty()) {
        if (empty_line == 0) empty_line = static_cast<int>(l + 1);
        t.weights[k].push_back(0);
        continue;
      }
      any_weight = true;
      t.weights[k].push_back(number(weight_columns[k]));
    }
  }
  if (!any_weight) t.weights.clear();
  else if (empty_line > 0)
    throw InputError({file, empty_line, 0}, "w", "empty weight cell in a trace whose other rows have weights");
  return t;
}

}  // namespace formbench
