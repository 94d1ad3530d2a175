#include "formbench/experiment/compare.hpp"

#include <cmath>
#include <sstream>

#include "formbench/core/atomic_file.hpp"
#include "formbench/core/input_error.hpp"
#include "formbench/core/read_error.hpp"

namespace formbench {

Tables read_compared_tables(const std::filesystem::path& folder_or_file) {
  std::filesystem::path f = folder_or_file;
  if (std::filesystem::is_directory(f)) f /= "tables.csv";
  if (!std::filesystem::is_regular_file(f)) throw InputError({f.string()}, "", "no tables.csv here");
  try {
    return tables_from_csv(read_file(f));
  } catch (const InputError&) {
    throw;
  } catch (const ReadError&) {
    throw;
  } catch (const std::exception& e) {
    throw InputError({f.string()}, "", e.what());
  }
}

TablesComparison compare_cells(const Tables& current, const Tables& baseline, double tolerance) {
  TablesComparison out;
  out.tolerance = tolerance;
  auto describe = [](const std::optional<double>& v) {
    return v ? format_number(*v) : std::string("n/a");
  };
  for (const TableCell* b : table_rows(baseline)) {
    CellComparison row;
    row.true_cost = true_cost_word(*b), row.environment = environment_word(*b), row.method = b->method;
    row.in_baseline = true;
    row.baseline_relative = b->relative;
    row.baseline_failed = b->failed;
    const TableCell* c = current.find_row(*b);
    if (!c) {
      row.moves.push_back("missing in current");
      out.cells.push_back(std::move(row));
      continue;
    }
    row.in_current = true;
    row.current_relative = c->relative;
    row.current_failed = c->failed;
    bool moved = false;
    if (b->relative.has_value() != c->relative.has_value()) {
      moved = true;
    } else if (b->relative) {
      moved = std::fabs(*c->relative - *b->relative) > tolerance * std::max(1.0, std::fabs(*b->relative));
    }
    if (moved) {
      std::ostringstream os;
      os << "relative " << describe(b->relative) << " -> " << describe(c->relative);
      if (b->relative && c->relative && *b->relative != 0)
        os << " (" << (*c->relative >= *b->relative ? "+" : "") << std::fixed
           << 100.0 * (*c->relative - *b->relative) / *b->relative << "%)";
      row.moves.push_back(os.str());
    }
    if (c->failed != b->failed)
      row.moves.push_back("failed trials " + std::to_string(b->failed) + " -> " + std::to_string(c->failed));
    out.cells.push_back(std::move(row));
  }
  for (const TableCell* c : table_rows(current))
    if (!baseline.find_row(*c)) {
      CellComparison row;
      row.true_cost = true_cost_word(*c), row.environment = environment_word(*c), row.method = c->method;
      row.in_current = true;
      row.current_relative = c->relative;
      row.current_failed = c->failed;
      row.moves.push_back("missing in baseline");
      out.cells.push_back(std::move(row));
    }
  return out;
}

std::vector<CellDrift> compare_tables(const Tables& current, const Tables& baseline, double tolerance) {
  std::vector<CellDrift> drifts;
  for (const CellComparison& row : compare_cells(current, baseline, tolerance).cells)
    for (const std::string& what : row.moves) drifts.push_back({row.true_cost, row.environment, row.method, what});
  return drifts;
}

}  // namespace formbench
