#include "eval/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace eval {

namespace {

constexpr double kWidth = 640.0;
constexpr double kHeight = 400.0;
constexpr double kLeft = 70.0;
constexpr double kRight = 150.0;  // room for the legend
constexpr double kTop = 40.0;
constexpr double kBottom = 60.0;
constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd"};

std::string escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// About five round tick values covering [low, high] (Heckbert's "nice numbers").
std::vector<double> nice_ticks(double low, double high) {
  const double span = high - low;
  const double raw_step = span / 5.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw_step)));
  const double fraction = raw_step / magnitude;
  const double step = (fraction < 1.5   ? 1.0
                       : fraction < 3.0 ? 2.0
                       : fraction < 7.0 ? 5.0
                                        : 10.0) *
                      magnitude;
  std::vector<double> ticks;
  for (double tick = std::ceil(low / step) * step; tick <= high + 1e-9 * span; tick += step) {
    ticks.push_back(std::abs(tick) < 1e-12 * span ? 0.0 : tick);
  }
  return ticks;
}

std::string format_tick(double value) {
  std::ostringstream out;
  if (std::abs(value) >= 1e4) {
    out << value / 1e3 << "k";
  } else {
    out << value;
  }
  return out.str();
}

class Canvas {
 public:
  Canvas(double x_low, double x_high, double y_low, double y_high)
      : x_low_(x_low), x_high_(x_high), y_low_(y_low), y_high_(y_high) {
    svg_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\""
         << kHeight << "\" viewBox=\"0 0 " << kWidth << ' ' << kHeight
         << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
         << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  }
  double x(double value) const {
    return kLeft + (value - x_low_) / (x_high_ - x_low_) * (kWidth - kLeft - kRight);
  }
  double y(double value) const {
    return kHeight - kBottom - (value - y_low_) / (y_high_ - y_low_) * (kHeight - kTop - kBottom);
  }
  void text(double x, double y, const std::string& content, const char* anchor = "middle",
            const char* extra = "") {
    svg_ << "<text x=\"" << x << "\" y=\"" << y << "\" text-anchor=\"" << anchor << "\"" << extra
         << ">" << escape(content) << "</text>\n";
  }
  void line(double x1, double y1, double x2, double y2, const char* colour, double width = 1.0) {
    svg_ << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2
         << "\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\"/>\n";
  }
  void rect(double x, double y, double w, double h, const char* colour) {
    svg_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h
         << "\" fill=\"" << colour << "\"/>\n";
  }
  void polyline(const std::vector<double>& xs, const std::vector<double>& ys, const char* colour) {
    svg_ << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
    for (std::size_t i = 0; i < xs.size(); ++i) svg_ << x(xs[i]) << ',' << y(ys[i]) << ' ';
    svg_ << "\"/>\n";
  }
  void frame(const std::string& title, const std::string& y_label, bool x_ticks) {
    text(kWidth / 2 - (kRight - kLeft) / 2, kTop / 2 + 4, title, "middle", " font-size=\"15\"");
    text(16, (kHeight - kBottom + kTop) / 2, y_label, "middle",
         (" transform=\"rotate(-90 16 " + std::to_string((kHeight - kBottom + kTop) / 2) + ")\"")
             .c_str());
    for (double tick : nice_ticks(y_low_, y_high_)) {
      line(kLeft, y(tick), kWidth - kRight, y(tick), "#dddddd");
      text(kLeft - 6, y(tick) + 4, format_tick(tick), "end");
    }
    if (x_ticks) {
      for (double tick : nice_ticks(x_low_, x_high_)) {
        line(x(tick), kHeight - kBottom, x(tick), kHeight - kBottom + 5, "black");
        text(x(tick), kHeight - kBottom + 18, format_tick(tick));
      }
    }
    line(kLeft, kHeight - kBottom, kWidth - kRight, kHeight - kBottom, "black");
    line(kLeft, kTop, kLeft, kHeight - kBottom, "black");
  }
  std::string finish() {
    svg_ << "</svg>\n";
    return svg_.str();
  }

 private:
  double x_low_, x_high_, y_low_, y_high_;
  std::ostringstream svg_;
};

// Widens a degenerate range so that the axes have a span.
void widen(double& low, double& high) {
  if (high - low < 1e-12) {
    const double pad = std::max(1.0, std::abs(low) * 0.1);
    low -= pad;
    high += pad;
  }
}

}  // namespace

std::string line_plot_svg(const LinePlot& plot) {
  double x_low = std::numeric_limits<double>::infinity();
  double x_high = -x_low, y_low = x_low, y_high = -x_low;
  for (const Series& s : plot.series) {
    if (s.xs.size() != s.ys.size()) {
      throw std::invalid_argument("line_plot_svg: series '" + s.name + "' has " +
                                  std::to_string(s.xs.size()) + " xs but " +
                                  std::to_string(s.ys.size()) + " ys");
    }
    for (std::size_t i = 0; i < s.xs.size(); ++i) {
      x_low = std::min(x_low, s.xs[i]);
      x_high = std::max(x_high, s.xs[i]);
      y_low = std::min(y_low, s.ys[i]);
      y_high = std::max(y_high, s.ys[i]);
    }
  }
  if (!std::isfinite(x_low)) throw std::invalid_argument("line_plot_svg: no points to draw");
  widen(x_low, x_high);
  widen(y_low, y_high);
  Canvas canvas(x_low, x_high, y_low, y_high);
  canvas.frame(plot.title, plot.y_label, true);
  canvas.text(kLeft + (kWidth - kLeft - kRight) / 2, kHeight - 18, plot.x_label);
  for (std::size_t i = 0; i < plot.series.size(); ++i) {
    const char* colour = kColours[i % std::size(kColours)];
    canvas.polyline(plot.series[i].xs, plot.series[i].ys, colour);
    const double legend_y = kTop + 16.0 * i;
    canvas.line(kWidth - kRight + 10, legend_y, kWidth - kRight + 30, legend_y, colour, 2.0);
    canvas.text(kWidth - kRight + 34, legend_y + 4, plot.series[i].name, "start");
  }
  return canvas.finish();
}

std::string bar_plot_svg(const BarPlot& plot) {
  if (plot.bars.empty()) throw std::invalid_argument("bar_plot_svg: no bars to draw");
  if (!(plot.y_max > 0.0)) {
    throw std::invalid_argument("bar_plot_svg: y_max must be > 0 (got " +
                                std::to_string(plot.y_max) + ")");
  }
  const double n = plot.bars.size();
  Canvas canvas(0.0, n, 0.0, plot.y_max);
  canvas.frame(plot.title, plot.y_label, false);
  for (std::size_t i = 0; i < plot.bars.size(); ++i) {
    const Bar& bar = plot.bars[i];
    const char* colour = kColours[i % std::size(kColours)];
    const double left = canvas.x(i + 0.2);
    const double right = canvas.x(i + 0.8);
    const double centre = canvas.x(i + 0.5);
    const double top = canvas.y(std::clamp(bar.value, 0.0, plot.y_max));
    canvas.rect(left, top, right - left, canvas.y(0.0) - top, colour);
    const double whisker_low = canvas.y(std::clamp(bar.interval.lower, 0.0, plot.y_max));
    const double whisker_high = canvas.y(std::clamp(bar.interval.upper, 0.0, plot.y_max));
    canvas.line(centre, whisker_low, centre, whisker_high, "black", 1.5);
    canvas.line(centre - 8, whisker_low, centre + 8, whisker_low, "black", 1.5);
    canvas.line(centre - 8, whisker_high, centre + 8, whisker_high, "black", 1.5);
    canvas.text(centre, kHeight - kBottom + 18, bar.label);
    std::ostringstream value;
    value.precision(3);
    value << bar.value;
    canvas.text(centre, whisker_high - 6, value.str());
  }
  return canvas.finish();
}

}  // namespace eval
