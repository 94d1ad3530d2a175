#pragma once
// Plots of report.html as inline SVG text (no script, no network): a strip plot of values per
// group (the spread over trials of a table cell) and a line plot (weights over time). Every value
// stays inspectable: each dot carries a tooltip, each panel a <title>.
#include <string>
#include <vector>

namespace formbench {

/// Size of one plot in CSS pixels.
struct PlotBox {
  int width = 250, height = 180;
};

/// The method colours of the figure scripts (scripts/plot_common.py METHOD_PALETTE), by place in
/// the list, so a method has one colour in the PNG figures and the page.
const std::string& palette_colour(std::size_t index);

/// Round tick values covering [lo, hi], about `about` of them (1, 2 or 5 times a power of ten
/// apart); lo < hi, both finite.
std::vector<double> axis_ticks(double lo, double hi, int about);

struct StripGroup {
  std::string label, colour;
  std::vector<double> values;            ///< finite values; a group may be empty (drawn as "none")
  std::vector<std::string> value_notes;  ///< one tooltip per value, or empty
};

/// One column per group: each value a dot (spread sideways in their order, not at random), the
/// group's mean a bar.
std::string strip_plot_svg(const std::string& title, const std::string& y_label, const std::vector<StripGroup>& groups,
                           PlotBox box = {});

struct LineSeries {
  std::string label, colour;
  std::vector<double> x, y;  ///< equally long, finite
};

/// Lines over a shared x axis, with a legend under the plot.
std::string line_plot_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<LineSeries>& series, PlotBox box = {});

}  // namespace formbench
