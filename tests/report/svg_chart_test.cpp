// The report charts' layout rules (issue 23 (7)): headroom above the highest
// curve and bar, bands clipped by the caller stay inside the frame, dashed
// series are marked as such in the SVG and in the legend.
#include <sinew/report/svg_chart.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace svg = sinew::report::svg;

// y pixel of the plot frame's top edge (the axes group's <rect>).
double frameTop(const std::string& s) {
  std::smatch m;
  EXPECT_TRUE(std::regex_search(s, m, std::regex("<rect x=\"[-0-9.]+\" y=\"([-0-9.]+)\" width=\"[-0-9.]+\" height=\"([-0-9.]+)\"")));
  return std::stod(m[1]);
}

double frameHeight(const std::string& s) {
  std::smatch m;
  std::regex_search(s, m, std::regex("<rect x=\"[-0-9.]+\" y=\"[-0-9.]+\" width=\"[-0-9.]+\" height=\"([-0-9.]+)\""));
  return std::stod(m[1]);
}

// Smallest y pixel of every polyline point (the highest point drawn).
double highestPolylinePoint(const std::string& s) {
  double top = 1e9;
  const std::regex pl("<polyline points=\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(s.begin(), s.end(), pl); it != std::sregex_iterator(); ++it) {
    std::istringstream pts((*it)[1].str());
    std::string xy;
    while (pts >> xy) top = std::min(top, std::stod(xy.substr(xy.find(',') + 1)));
  }
  return top;
}

TEST(SvgChart, LineChartsHaveHeadroomAboveTheHighestCurve) {
  // Before: a curve whose maximum is a tick value (1.0) touched the frame's top.
  for (double peak : {1.0, 0.8, 250.0, 3.7}) {
    svg::LineChart c;
    c.kind = "test";
    svg::LineSeries s{"a", {0, 1, 2, 3}, {0, peak / 2, peak, peak / 3}};
    c.series.push_back(s);
    const std::string out = svg::renderLineChart(c);
    const double top = frameTop(out), h = frameHeight(out);
    EXPECT_GT(highestPolylinePoint(out) - top, 0.03 * h) << "peak " << peak << ": the curve touches the frame";
  }
}

TEST(SvgChart, BarChartsHaveHeadroomAboveTheTallestBar) {
  svg::BarChart c;
  c.kind = "test";
  c.categories = {"a", "b"};
  c.groups.push_back({"g", "#123456", {500.0, 1000.0}, {}});
  const std::string out = svg::renderBarChart(c);
  const double top = frameTop(out), h = frameHeight(out);
  const size_t g0 = out.find("<g class=\"series\" data-name=\"g\"");
  ASSERT_NE(g0, std::string::npos);
  const std::string group = out.substr(g0, out.find("</g>", g0) - g0);
  double highest = 1e9;
  const std::regex bar("<rect x=\"[-0-9.]+\" y=\"([-0-9.]+)\"");
  for (auto it = std::sregex_iterator(group.begin(), group.end(), bar); it != std::sregex_iterator(); ++it)
    highest = std::min(highest, std::stod((*it)[1].str()));
  ASSERT_LT(highest, 1e9) << "no bar found";
  EXPECT_GT(highest - top, 0.03 * h);
}

TEST(SvgChart, DashedSeriesAreDashedInTheChartAndTheLegend) {
  svg::LineChart c;
  c.kind = "test";
  svg::LineSeries a{"solid one", {0, 1}, {0, 1}};
  svg::LineSeries b{"dashed one", {0, 1}, {0, 1}};
  b.dashed = true;
  b.marker = 2;
  c.series = {a, b};
  const std::string out = svg::renderLineChart(c);
  EXPECT_NE(out.find("data-name=\"dashed one\" fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"1.2\" "
                     "stroke-opacity=\"1\" stroke-linejoin=\"round\" stroke-dasharray"),
            std::string::npos);
  // Two curves on top of each other stay distinguishable: one dashed entry in the legend too.
  size_t dashes = 0;
  for (size_t p = out.find("stroke-dasharray"); p != std::string::npos; p = out.find("stroke-dasharray", p + 1)) ++dashes;
  EXPECT_GE(dashes, 2u) << "the dashed series and its legend sample";
  EXPECT_NE(out.find("<circle"), std::string::npos) << "markers of the dashed series";
}

}  // namespace
