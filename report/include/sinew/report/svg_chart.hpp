// Small static SVG charts (line charts with bands, grouped bar charts) for
// self-contained HTML reports: no JavaScript, no network, deterministic text.
//
// Every chart is one <svg class="chart" data-kind="..."> element; every data
// series is a <g class="series" data-name="..."> and every band a
// <g class="band">, so a page script (or a test) can count what was drawn.
#pragma once

#include <string>
#include <vector>

namespace sinew::report::svg {

/// A polyline y(x). NaN values break the line.
struct LineSeries {
  std::string name;           ///< tooltip (<title>) and legend text
  std::vector<double> x, y;
  std::string color = "#1f77b4";
  double width = 1.2;         ///< stroke width [px]
  double opacity = 1.0;
  bool dashed = false;
  bool in_legend = true;
  double marker = 0;          ///< > 0: a circle of this radius [px] at every point
  bool line = true;           ///< false: markers only (scattered points)
  bool hollow = false;        ///< markers drawn as rings
};

/// A filled area between lo(x) and hi(x) (e.g. mean ± SD).
struct Band {
  std::string name;
  std::vector<double> x, lo, hi;
  std::string color = "#888888";
  double opacity = 0.25;
};

struct LineChart {
  std::string kind;           ///< data-kind attribute (what the chart shows)
  std::string title, x_label, y_label;  ///< labels carry units, e.g. "time [s]"
  std::vector<Band> bands;    ///< drawn first (below the lines)
  std::vector<LineSeries> series;
  std::string legend_note;    ///< extra legend line, e.g. "thin lines: 24 trials"
  int width = 460, height = 290;  ///< [px]
  bool zero_line = false;     ///< draw y = 0 when in range
  bool log_y = false;         ///< logarithmic y axis (decades); values <= 0 are not drawn
};

/// One bar per category and group (groups side by side within a category).
struct BarGroup {
  std::string name;
  std::string color = "#1f77b4";
  std::vector<double> values;     ///< one per category
  std::vector<bool> highlight;    ///< optional, per category: red outline
};

struct BarChart {
  std::string kind, title, y_label;
  std::vector<std::string> categories;  ///< x labels (rotated)
  std::vector<bool> category_highlight; ///< optional: red category label
  std::vector<BarGroup> groups;
  std::string legend_note;
  int width = 940, height = 340;
  bool log_y = false;                   ///< logarithmic y axis; bars start at the bottom decade
  std::string highlight_note = " (reserve > 10 %)";  ///< appended (raw) to a highlighted bar's tooltip
};

/// Renders the chart as an <svg> element (text). Empty or all-NaN data gives
/// a chart with axes and a "no data" note, never NaN in the output.
std::string renderLineChart(const LineChart& chart);
std::string renderBarChart(const BarChart& chart);

/// `n` distinct, colour-blind friendly colours (cycled palette), "#rrggbb".
std::string paletteColor(size_t i);

/// XML/HTML text escaping (&, <, >, ", ').
std::string escapeXml(const std::string& s);

/// "Nice" axis ticks (1, 2, 5 × 10^k steps) covering [lo, hi], about `n` of them.
std::vector<double> niceTicks(double lo, double hi, int n = 5);

}  // namespace sinew::report::svg
