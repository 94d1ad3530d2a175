#include "formbench/report/svg_plots.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "formbench/core/printf_text.hpp"
#include "formbench/report/html.hpp"

namespace formbench {
namespace {

std::string coordinate(double v) { return printf_text("%.1f", v); }

std::string tick_text(double v) {
  if (std::fabs(v) < 1e-12) return "0";
  return printf_text("%.3g", v);
}

/// [lo, hi] of `values` widened so that a single value or equal values still get an axis.
std::pair<double, double> value_range(const std::vector<double>& values, bool include_zero) {
  double lo = values.empty() ? 0 : *std::min_element(values.begin(), values.end());
  double hi = values.empty() ? 1 : *std::max_element(values.begin(), values.end());
  if (include_zero) lo = std::min(lo, 0.0);
  if (hi - lo <= 1e-12 * std::max(1.0, std::fabs(hi))) {
    const double pad = std::fabs(hi) > 0 ? 0.1 * std::fabs(hi) : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double pad = 0.06 * (hi - lo);
  return {include_zero && lo >= 0 ? lo : lo - pad, hi + pad};
}

struct Frame {
  double left, right, top, bottom;  // plot area in pixels
  double lo, hi;                    // y range
  double y(double v) const { return bottom - (v - lo) / (hi - lo) * (bottom - top); }
};

void y_axis(std::ostringstream& os, const Frame& f, const std::string& y_label) {
  const std::vector<double> ticks = axis_ticks(f.lo, f.hi, 4);
  for (double t : ticks) {
    const std::string y = coordinate(f.y(t));
    os << "<line class=\"grid\" x1=\"" << coordinate(f.left) << "\" x2=\"" << coordinate(f.right) << "\" y1=\"" << y
       << "\" y2=\"" << y << "\"/><text class=\"tick\" x=\"" << coordinate(f.left - 4) << "\" y=\"" << y
       << "\" text-anchor=\"end\" dominant-baseline=\"middle\">" << tick_text(t) << "</text>";
  }
  os << "<line class=\"axis\" x1=\"" << coordinate(f.left) << "\" x2=\"" << coordinate(f.left) << "\" y1=\""
     << coordinate(f.top) << "\" y2=\"" << coordinate(f.bottom) << "\"/>";
  const std::string middle = coordinate((f.top + f.bottom) / 2);
  os << "<text class=\"label\" x=\"11\" y=\"" << middle << "\" text-anchor=\"middle\" transform=\"rotate(-90 11 "
     << middle << ")\">" << escape_html(y_label) << "</text>";
}

std::string open_svg(const std::string& title, PlotBox box, int height) {
  std::ostringstream os;
  os << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" role=\"img\" width=\"" << box.width
     << "\" height=\"" << height << "\" viewBox=\"0 0 " << box.width << ' ' << height << "\" aria-label=\""
     << escape_html(title) << "\"><title>" << escape_html(title) << "</title>";
  return os.str();
}

}  // namespace

const std::string& palette_colour(std::size_t index) {
  static const std::vector<std::string> kPalette = {"#1f77b4", "#ff7f0e", "#2ca02c", "#9467bd", "#8c564b",
                                                    "#e377c2", "#7f7f7f", "#bcbd22", "#17becf", "#d62728"};
  return kPalette[index % kPalette.size()];
}

std::vector<double> axis_ticks(double lo, double hi, int about) {
  if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi) || about < 1)
    throw std::invalid_argument("axis_ticks: needs finite lo < hi and about >= 1");
  const double raw = (hi - lo) / about;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> ticks;
  for (double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  return ticks;
}

std::string strip_plot_svg(const std::string& title, const std::string& y_label, const std::vector<StripGroup>& groups,
                           PlotBox box) {
  std::vector<double> all;
  for (const StripGroup& g : groups) all.insert(all.end(), g.values.begin(), g.values.end());
  const auto [lo, hi] = value_range(all, false);
  const Frame f{48, box.width - 6.0, 22, box.height - 30.0, lo, hi};
  std::ostringstream os;
  os << open_svg(title, box, box.height);
  os << "<text class=\"title\" x=\"" << coordinate((f.left + f.right) / 2) << "\" y=\"14\" text-anchor=\"middle\">"
     << escape_html(title) << "</text>";
  y_axis(os, f, y_label);
  const double slot = (f.right - f.left) / std::max<std::size_t>(1, groups.size());
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const StripGroup& group = groups[g];
    const double centre = f.left + slot * (g + 0.5);
    os << "<text class=\"tick\" x=\"" << coordinate(centre) << "\" y=\"" << coordinate(f.bottom + 14)
       << "\" text-anchor=\"middle\">" << escape_html(group.label) << "</text>";
    if (group.values.empty()) {
      os << "<text class=\"tick\" x=\"" << coordinate(centre) << "\" y=\"" << coordinate((f.top + f.bottom) / 2)
         << "\" text-anchor=\"middle\">none</text>";
      continue;
    }
    // Dots side by side in their order (a strip, not a jitter: the same page every time).
    const double spacing = std::min(5.0, 0.6 * slot / std::max<std::size_t>(1, group.values.size()));
    double sum = 0;
    for (std::size_t k = 0; k < group.values.size(); ++k) {
      const double v = group.values[k];
      sum += v;
      const double x = centre + (k - (group.values.size() - 1) / 2.0) * spacing;
      os << "<circle cx=\"" << coordinate(x) << "\" cy=\"" << coordinate(f.y(v)) << "\" r=\"3\" fill=\""
         << group.colour << "\" fill-opacity=\"0.75\">";
      if (k < group.value_notes.size()) os << "<title>" << escape_html(group.value_notes[k]) << "</title>";
      os << "</circle>";
    }
    const double mean_y = f.y(sum / group.values.size());
    os << "<line class=\"mean\" x1=\"" << coordinate(centre - 0.35 * slot) << "\" x2=\""
       << coordinate(centre + 0.35 * slot) << "\" y1=\"" << coordinate(mean_y) << "\" y2=\"" << coordinate(mean_y)
       << "\" stroke=\"" << group.colour << "\"/>";
  }
  os << "</svg>";
  return os.str();
}

std::string line_plot_svg(const std::string& title, const std::string& x_label, const std::string& y_label,
                          const std::vector<LineSeries>& series, PlotBox box) {
  std::vector<double> xs, ys;
  for (const LineSeries& s : series) {
    if (s.x.size() != s.y.size()) throw std::invalid_argument("line_plot_svg: x and y of '" + s.label + "' differ in length");
    xs.insert(xs.end(), s.x.begin(), s.x.end());
    ys.insert(ys.end(), s.y.begin(), s.y.end());
  }
  const auto [ylo, yhi] = value_range(ys, true);
  double xlo = xs.empty() ? 0 : *std::min_element(xs.begin(), xs.end());
  double xhi = xs.empty() ? 1 : *std::max_element(xs.begin(), xs.end());
  if (!(xhi > xlo)) xhi = xlo + 1;
  // The legend: one row of labels per four series under the x axis and its label.
  const int legend_rows = static_cast<int>((series.size() + 3) / 4);
  const int height = box.height + 8 + 16 * legend_rows;
  const Frame f{48, box.width - 8.0, 22, box.height - 34.0, ylo, yhi};
  auto x_of = [&](double x) { return f.left + (x - xlo) / (xhi - xlo) * (f.right - f.left); };
  std::ostringstream os;
  os << open_svg(title, box, height);
  os << "<text class=\"title\" x=\"" << coordinate((f.left + f.right) / 2) << "\" y=\"14\" text-anchor=\"middle\">"
     << escape_html(title) << "</text>";
  y_axis(os, f, y_label);
  for (double t : axis_ticks(xlo, xhi, 5))
    os << "<text class=\"tick\" x=\"" << coordinate(x_of(t)) << "\" y=\"" << coordinate(f.bottom + 13)
       << "\" text-anchor=\"middle\">" << tick_text(t) << "</text>";
  os << "<line class=\"axis\" x1=\"" << coordinate(f.left) << "\" x2=\"" << coordinate(f.right) << "\" y1=\""
     << coordinate(f.bottom) << "\" y2=\"" << coordinate(f.bottom) << "\"/>";
  os << "<text class=\"label\" x=\"" << coordinate((f.left + f.right) / 2) << "\" y=\"" << coordinate(f.bottom + 27)
     << "\" text-anchor=\"middle\">" << escape_html(x_label) << "</text>";
  for (const LineSeries& s : series) {
    os << "<polyline fill=\"none\" stroke=\"" << s.colour << "\" stroke-width=\"1.3\" points=\"";
    for (std::size_t k = 0; k < s.x.size(); ++k)
      os << (k ? " " : "") << coordinate(x_of(s.x[k])) << ',' << coordinate(f.y(s.y[k]));
    os << "\"><title>" << escape_html(s.label) << "</title></polyline>";
  }
  const double column = (box.width - 20) / 4.0;
  for (std::size_t k = 0; k < series.size(); ++k) {
    const double x = 10 + column * (k % 4);
    const double y = box.height + 12 + 16.0 * (k / 4);
    os << "<rect x=\"" << coordinate(x) << "\" y=\"" << coordinate(y - 8) << "\" width=\"10\" height=\"3\" fill=\""
       << series[k].colour << "\"/><text class=\"tick\" x=\"" << coordinate(x + 14) << "\" y=\"" << coordinate(y - 4)
       << "\" dominant-baseline=\"middle\">" << escape_html(series[k].label) << "</text>";
  }
  os << "</svg>";
  return os.str();
}

}  // namespace formbench
