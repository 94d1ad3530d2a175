#include "formbench/experiment/compare.hpp"

#include <cmath>
#include <sstream>

namespace formbench {

std::vector<CellDrift> compare_tables(const Tables& current, const Tables& baseline, double tolerance) {
  std::vector<CellDrift> drifts;
  auto all_cells = [](const Tables& t) {
    std::vector<const TableCell*> v;
    for (const auto* group : {&t.cells, &t.totals, &t.overall})
      for (const auto& c : *group) v.push_back(&c);
    return v;
  };
  auto describe = [](const std::optional<double>& v) {
    return v ? format_number(*v) : std::string("n/a");
  };
  for (const TableCell* b : all_cells(baseline)) {
    const TableCell* c = current.find(b->true_cost, b->environment, b->method);
    if (!c) {
      drifts.push_back({b->true_cost, b->environment, b->method, "missing in current"});
      continue;
    }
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
      drifts.push_back({b->true_cost, b->environment, b->method, os.str()});
    }
    if (c->failed != b->failed)
      drifts.push_back({b->true_cost, b->environment, b->method,
                        "failed trials " + std::to_string(b->failed) + " -> " + std::to_string(c->failed)});
  }
  for (const TableCell* c : all_cells(current))
    if (!baseline.find(c->true_cost, c->environment, c->method))
      drifts.push_back({c->true_cost, c->environment, c->method, "missing in baseline"});
  return drifts;
}

}  // namespace formbench
