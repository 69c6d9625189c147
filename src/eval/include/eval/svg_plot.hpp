#pragma once
// A small SVG writer for the two plots of a report: learning curves and success-rate bars with
// interval whiskers. Plain SVG 1.1 text, viewable in any browser.
#include <string>
#include <vector>

#include "eval/wilson_interval.hpp"

namespace eval {

/// One polyline of a line plot; xs and ys have equal length.
struct Series {
  std::string name;
  std::vector<double> xs;
  std::vector<double> ys;
};

struct LinePlot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<Series> series;
};

/// One bar with its interval whisker.
struct Bar {
  std::string label;
  double value = 0.0;
  Interval interval;
};

struct BarPlot {
  std::string title;
  std::string y_label;
  std::vector<Bar> bars;
  double y_max = 1.0;  // top of the value axis
};

/// SVG text of `plot`. Throws std::invalid_argument if a series has xs and ys of different
/// lengths, or there is no point to draw.
std::string line_plot_svg(const LinePlot& plot);

/// SVG text of `plot`. Throws std::invalid_argument if there are no bars or y_max <= 0.
std::string bar_plot_svg(const BarPlot& plot);

}  // namespace eval
