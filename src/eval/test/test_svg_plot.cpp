#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

#include "eval/svg_plot.hpp"

namespace {

std::size_t count(const std::string& text, const std::string& pattern) {
  std::size_t n = 0;
  for (std::size_t at = text.find(pattern); at != std::string::npos;
       at = text.find(pattern, at + 1))
    ++n;
  return n;
}

TEST(SvgPlot, LinePlotDrawsOnePolylinePerSeriesWithALegend) {
  eval::LinePlot plot;
  plot.title = "PPO <feeding> & co";
  plot.x_label = "environment steps";
  plot.y_label = "mean return";
  plot.series = {{"return", {0, 1000, 2000}, {-5, -2, 1}}, {"success", {0, 2000}, {0, 0.3}}};
  const std::string svg = eval::line_plot_svg(plot);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_THAT(svg, testing::EndsWith("</svg>\n"));
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_THAT(svg, testing::HasSubstr("PPO &lt;feeding&gt; &amp; co"));
  EXPECT_THAT(svg, testing::HasSubstr(">success</text>"));
}

TEST(SvgPlot, BarPlotDrawsBarsWithWhiskers) {
  eval::BarPlot plot;
  plot.title = "success";
  plot.bars = {{"PPO", 0.33, {0.27, 0.40}}, {"Diffusion", 0.86, {0.80, 0.90}}};
  const std::string svg = eval::bar_plot_svg(plot);
  EXPECT_EQ(count(svg, "<rect"), 3u);  // background and two bars
  EXPECT_THAT(svg, testing::HasSubstr(">0.86</text>"));
  EXPECT_THAT(svg, testing::HasSubstr(">Diffusion</text>"));
}

TEST(SvgPlot, RejectsPlotsWithNothingToDraw) {
  EXPECT_THAT([] { eval::line_plot_svg({}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("no points")));
  eval::LinePlot mismatched;
  mismatched.series = {{"bad", {1, 2}, {1}}};
  EXPECT_THAT([&] { eval::line_plot_svg(mismatched); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("'bad' has 2 xs")));
  EXPECT_THAT([] { eval::bar_plot_svg({}); },
              testing::ThrowsMessage<std::invalid_argument>(testing::HasSubstr("no bars")));
}

TEST(SvgPlot, HandlesASinglePoint) {
  eval::LinePlot plot;
  plot.series = {{"one", {5}, {5}}};
  EXPECT_THAT(eval::line_plot_svg(plot), testing::HasSubstr("<polyline"));
}

}  // namespace
