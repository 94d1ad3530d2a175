#pragma once
// The weights over time of one trace CSV (`formbench trial --trace`, docs/results.md "Trace CSV"):
// the columns time_s and w0, w1, ... (the weights alpha_k of the surrogate at each step's plan,
// Algorithm 1; empty cells for methods without weights).
#include <string>
#include <vector>

namespace formbench {

struct WeightTrace {
  std::string file;
  std::vector<double> time_s;                ///< per step kept
  std::vector<std::vector<double>> weights;  ///< [k][step]: w<k> at each step kept
  int steps = 0;                             ///< rows of the trace
  int stride = 1;                            ///< every stride-th step is kept (and the last)
};

/// Read `csv` (the text of `file`), keeping every stride-th step so that at most `max_points`
/// remain, and the last. No w<k> columns, or only empty cells: no weights (an FS or AF trace).
/// Throws InputError naming the file, line and column of a missing time_s column, a row of the
/// wrong length or a cell that is not a number.
WeightTrace weights_from_trace_csv(const std::string& csv, const std::string& file, int max_points = 600);

}  // namespace formbench
