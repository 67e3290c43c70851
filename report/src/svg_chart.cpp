// Static SVG line and bar charts (see svg_chart.hpp).
#include <sinew/report/svg_chart.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace sinew::report::svg {

namespace {

constexpr double kLeft = 64, kRight = 14, kTop = 30, kBottom = 42;  // plot margins [px]
constexpr double kLegendRow = 16;                                   // legend line height [px]
constexpr double kCharWidth = 6.2;                                  // ~11 px sans-serif

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.1f", v);
  return b;
}

std::string tickLabel(double v, double step) {
  char b[32];
  const int digits = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  std::snprintf(b, sizeof b, "%.*f", std::min(digits, 6), std::abs(v) < step * 1e-6 ? 0.0 : v);
  return b;
}

// A power-of-ten tick label: decimals for 0.01 ... 1000, else 10 with a superscript exponent.
std::string powerLabel(double k) {
  const long e = std::lround(k);
  if (e >= 0 && e <= 3) return std::to_string(static_cast<long>(std::lround(std::pow(10.0, e))));
  if (e < 0 && e >= -2) return e == -1 ? "0.1" : "0.01";
  return "10<tspan dy=\"-5\" font-size=\"8\">" + std::string(e < 0 ? "\u2212" : "") + std::to_string(std::labs(e)) +
         "</tspan>";
}

struct Range {
  double lo = std::numeric_limits<double>::infinity(), hi = -std::numeric_limits<double>::infinity();
  void add(double v) {
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool valid() const { return lo <= hi; }
  void pad() {
    if (!valid()) lo = 0, hi = 1;
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) lo -= 0.5, hi += 0.5;
  }
  // 6 % of the range above the data and below it (not below a zero baseline),
  // so the highest curve or bar does not touch the frame (issue 23).
  void headroom() {
    const double d = 0.06 * (hi - lo);
    if (lo != 0) lo -= d;
    hi += d;
  }
};

struct LegendItem {
  std::string name, color, kind;  // kind: line | dashed | band | bar | dot | ring | note
};

// Log axis (values already log10): whole decades covering r, at most ~8 ticks.
void logTicks(Range r, std::vector<double>& ticks, double& step, double& lo, double& hi) {
  if (!r.valid()) r.lo = 0, r.hi = 1;
  lo = std::floor(r.lo + 1e-9);
  hi = std::ceil(r.hi - 1e-9);
  if (hi - lo < 1) hi = lo + 1;
  step = std::max(1.0, std::ceil((hi - lo) / 8));
  ticks.clear();
  for (double v = lo; v <= hi + 1e-9; v += step) ticks.push_back(v);
  hi = std::max(hi, ticks.back());
}

// Legend rows below the x label; returns the height used.
double legendHeight(const std::vector<LegendItem>& items, double width) {
  if (items.empty()) return 0;
  double x = kLeft, rows = 1;
  for (const auto& it : items) {
    const double w = 28 + kCharWidth * static_cast<double>(it.name.size()) + 12;
    if (x + w > width - kRight && x > kLeft) x = kLeft, ++rows;
    x += w;
  }
  return rows * kLegendRow + 4;
}

void drawLegend(std::ostringstream& o, const std::vector<LegendItem>& items, double width, double y0) {
  if (items.empty()) return;
  o << "<g class=\"legend\" font-size=\"11\">";
  double x = kLeft, y = y0;
  for (const auto& it : items) {
    const double w = 28 + kCharWidth * static_cast<double>(it.name.size()) + 12;
    if (x + w > width - kRight && x > kLeft) x = kLeft, y += kLegendRow;
    if (it.kind == "dot" || it.kind == "ring")
      o << "<circle cx=\"" << num(x + 11) << "\" cy=\"" << num(y - 4) << "\" r=\"3.5\" fill=\""
        << (it.kind == "dot" ? it.color : "none") << "\" stroke=\"" << it.color << "\" stroke-width=\"1.5\"/>";
    else if (it.kind == "band" || it.kind == "bar")
      o << "<rect x=\"" << num(x) << "\" y=\"" << num(y - 8) << "\" width=\"22\" height=\"9\" fill=\"" << it.color
        << "\" fill-opacity=\"" << (it.kind == "band" ? "0.35" : "1") << "\"/>";
    else if (it.kind != "note")
      o << "<line x1=\"" << num(x) << "\" y1=\"" << num(y - 4) << "\" x2=\"" << num(x + 22) << "\" y2=\""
        << num(y - 4) << "\" stroke=\"" << it.color << "\" stroke-width=\"2\""
        << (it.kind == "dashed" ? " stroke-dasharray=\"5 3\"" : "") << "/>";
    o << "<text x=\"" << num(it.kind == "note" ? x : x + 27) << "\" y=\"" << num(y) << "\">" << escapeXml(it.name)
      << "</text>";
    x += w;
  }
  o << "</g>";
}

void open(std::ostringstream& o, const std::string& kind, int w, int h, const std::string& title) {
  o << "<svg class=\"chart\" data-kind=\"" << escapeXml(kind) << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\""
    << w << "\" height=\"" << h << "\" viewBox=\"0 0 " << w << " " << h
    << "\" font-family=\"sans-serif\" role=\"img\"><title>" << escapeXml(title) << "</title>"
    << "<rect width=\"100%\" height=\"100%\" fill=\"#fff\"/>"
    << "<text x=\"" << num(w / 2.0) << "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">"
    << escapeXml(title) << "</text>";
}

// Axes, grid, tick labels and axis labels of the plot box [x0,x1]×[y0,y1] (pixels, y1 top).
void drawAxes(std::ostringstream& o, double x0, double x1, double y0, double y1, const std::vector<double>& yt,
              double ystep, double ylo, double yhi, const std::string& y_label, bool log_y = false) {
  auto py = [&](double v) { return y0 - (v - ylo) / (yhi - ylo) * (y0 - y1); };
  o << "<g class=\"axes\" font-size=\"10\" fill=\"#333\">";
  for (double v : yt) {
    o << "<line x1=\"" << num(x0) << "\" y1=\"" << num(py(v)) << "\" x2=\"" << num(x1) << "\" y2=\"" << num(py(v))
      << "\" stroke=\"#e3e3e3\"/>";
    o << "<text x=\"" << num(x0 - 5) << "\" y=\"" << num(py(v) + 3.5) << "\" text-anchor=\"end\">"
      << (log_y ? powerLabel(v) : tickLabel(v, ystep)) << "</text>";
  }
  o << "<rect x=\"" << num(x0) << "\" y=\"" << num(y1) << "\" width=\"" << num(x1 - x0) << "\" height=\""
    << num(y0 - y1) << "\" fill=\"none\" stroke=\"#555\"/>";
  o << "<text transform=\"translate(14," << num((y0 + y1) / 2) << ") rotate(-90)\" text-anchor=\"middle\" "
    << "font-size=\"11\">" << escapeXml(y_label) << "</text></g>";
}

}  // namespace

std::string escapeXml(const std::string& s) {
  std::string r;
  r.reserve(s.size());
  for (char c : s) switch (c) {
      case '&': r += "&amp;"; break;
      case '<': r += "&lt;"; break;
      case '>': r += "&gt;"; break;
      case '"': r += "&quot;"; break;
      case '\'': r += "&#39;"; break;
      default: r += c;
    }
  return r;
}

std::string paletteColor(size_t i) {
  // Okabe-Ito plus Tableau tones: distinguishable, readable on white.
  static const char* kColors[] = {"#0072b2", "#e69f00", "#009e73", "#cc79a7", "#56b4e9", "#d55e00",
                                  "#7f7f7f", "#bcbd22", "#8c564b", "#17becf", "#9467bd", "#2ca02c"};
  return kColors[i % (sizeof kColors / sizeof kColors[0])];
}

std::vector<double> niceTicks(double lo, double hi, int n) {
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return {lo};
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  std::vector<double> t;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + step * 1e-9; v += step) t.push_back(v);
  return t;
}

std::string renderLineChart(const LineChart& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto ty = [&](double v) { return !c.log_y ? v : v > 0 ? std::log10(v) : nan; };
  Range xr, yr;
  for (const auto& s : c.series) {
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k)
      if (std::isfinite(s.x[k]) && std::isfinite(ty(s.y[k]))) xr.add(s.x[k]), yr.add(ty(s.y[k]));
  }
  for (const auto& b : c.bands)
    for (size_t k = 0; k < b.x.size() && k < b.lo.size() && k < b.hi.size(); ++k)
      if (std::isfinite(ty(b.lo[k])) && std::isfinite(ty(b.hi[k])))
        xr.add(b.x[k]), yr.add(ty(b.lo[k])), yr.add(ty(b.hi[k]));
  const bool empty = !xr.valid();
  if (c.zero_line && !c.log_y && yr.valid()) yr.add(0);
  xr.pad();
  std::vector<double> yt;
  double ystep = 1, ylo = 0, yhi = 1;
  if (c.log_y) {
    logTicks(yr, yt, ystep, ylo, yhi);
  } else {
    yr.pad();
    yr.headroom();
    yt = niceTicks(yr.lo, yr.hi, 5);
    ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    ylo = std::min(yr.lo, yt.front());
    yhi = std::max(yr.hi, yt.back());
  }
  const auto xt = niceTicks(xr.lo, xr.hi, 6);
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;

  std::vector<LegendItem> legend;
  for (const auto& b : c.bands) legend.push_back({b.name, b.color, "band"});
  for (const auto& s : c.series)
    if (s.in_legend)
      legend.push_back({s.name, s.color, !s.line ? (s.hollow ? "ring" : "dot") : s.dashed ? "dashed" : "line"});
  if (!c.legend_note.empty()) legend.push_back({c.legend_note, "", "note"});
  const double W = c.width, lh = legendHeight(legend, W), H = c.height + lh;
  const double x0 = kLeft, x1 = W - kRight, y1 = kTop, y0 = c.height - kBottom;
  auto px = [&](double v) { return x0 + (v - xr.lo) / (xr.hi - xr.lo) * (x1 - x0); };
  auto py = [&](double v) { return y0 - (v - ylo) / (yhi - ylo) * (y0 - y1); };

  std::ostringstream o;
  open(o, c.kind, c.width, static_cast<int>(H), c.title);
  drawAxes(o, x0, x1, y0, y1, yt, ystep, ylo, yhi, c.y_label, c.log_y);
  o << "<g font-size=\"10\" fill=\"#333\">";
  for (double v : xt)
    o << "<text x=\"" << num(px(v)) << "\" y=\"" << num(y0 + 13) << "\" text-anchor=\"middle\">"
      << tickLabel(v, xstep) << "</text>";
  o << "<text x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num(y0 + 30) << "\" text-anchor=\"middle\" font-size=\"11\">"
    << escapeXml(c.x_label) << "</text></g>";
  if (empty)
    o << "<text x=\"" << num((x0 + x1) / 2) << "\" y=\"" << num((y0 + y1) / 2)
      << "\" text-anchor=\"middle\" fill=\"#999\">no data</text>";
  if (c.zero_line && !c.log_y && ylo < 0 && yhi > 0)
    o << "<line x1=\"" << num(x0) << "\" y1=\"" << num(py(0)) << "\" x2=\"" << num(x1) << "\" y2=\"" << num(py(0))
      << "\" stroke=\"#999\" stroke-width=\"0.8\"/>";

  for (const auto& b : c.bands) {
    std::string up, down;
    for (size_t k = 0; k < b.x.size() && k < b.lo.size() && k < b.hi.size(); ++k) {
      if (!std::isfinite(ty(b.lo[k])) || !std::isfinite(ty(b.hi[k]))) continue;
      up += num(px(b.x[k])) + "," + num(py(ty(b.hi[k]))) + " ";
      down = num(px(b.x[k])) + "," + num(py(ty(b.lo[k]))) + " " + down;
    }
    o << "<g class=\"band\" data-name=\"" << escapeXml(b.name) << "\"><polygon points=\"" << up << down
      << "\" fill=\"" << b.color << "\" fill-opacity=\"" << b.opacity << "\" stroke=\"none\"><title>"
      << escapeXml(b.name) << "</title></polygon></g>";
  }
  for (const auto& s : c.series) {
    o << "<g class=\"series\" data-name=\"" << escapeXml(s.name) << "\" fill=\"none\" stroke=\"" << s.color
      << "\" stroke-width=\"" << s.width << "\" stroke-opacity=\"" << s.opacity << "\" stroke-linejoin=\"round\""
      << (s.dashed ? " stroke-dasharray=\"5 3\"" : "") << "><title>" << escapeXml(s.name) << "</title>";
    std::string pts;
    auto flush = [&] {
      if (!pts.empty()) o << "<polyline points=\"" << pts << "\"/>";
      pts.clear();
    };
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (!std::isfinite(s.x[k]) || !std::isfinite(ty(s.y[k]))) {
        flush();
        continue;
      }
      if (s.marker > 0)
        o << "<circle cx=\"" << num(px(s.x[k])) << "\" cy=\"" << num(py(ty(s.y[k]))) << "\" r=\"" << s.marker
          << "\" fill=\"" << (s.hollow ? "none" : s.color) << "\"/>";
      if (s.line) pts += num(px(s.x[k])) + "," + num(py(ty(s.y[k]))) + " ";
    }
    flush();
    o << "</g>";
  }
  drawLegend(o, legend, W, c.height - 2 + kLegendRow * 0.5);
  o << "</svg>";
  return o.str();
}

std::string renderBarChart(const BarChart& c) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto ty = [&](double v) { return !c.log_y ? v : v > 0 ? std::log10(v) : nan; };
  Range yr;
  if (!c.log_y) yr.add(0);
  for (const auto& g : c.groups)
    for (double v : g.values) yr.add(ty(v));
  std::vector<double> yt;
  double ystep = 1, ylo = 0, yhi = 1;
  if (c.log_y) {
    logTicks(yr, yt, ystep, ylo, yhi);
  } else {
    yr.pad();
    yr.headroom();
    yt = niceTicks(0, yr.hi, 5);
    ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    ylo = std::min(0.0, yr.lo);
    yhi = std::max(yr.hi, yt.back());
  }
  size_t longest = 0;
  for (const auto& s : c.categories) longest = std::max(longest, s.size());
  const double label_h = std::min(150.0, 10 + 5.6 * static_cast<double>(longest) * 0.72);  // 45° labels

  std::vector<LegendItem> legend;
  for (const auto& g : c.groups) legend.push_back({g.name, g.color, "bar"});
  if (!c.legend_note.empty()) legend.push_back({c.legend_note, "", "note"});
  const double W = c.width, plot_h = c.height, lh = legendHeight(legend, W);
  const double H = plot_h + label_h + lh;
  const double x0 = kLeft, x1 = W - kRight, y1 = kTop, y0 = plot_h - 12;
  auto py = [&](double v) { return y0 - (v - ylo) / (yhi - ylo) * (y0 - y1); };

  std::ostringstream o;
  open(o, c.kind, c.width, static_cast<int>(H), c.title);
  drawAxes(o, x0, x1, y0, y1, yt, ystep, ylo, yhi, c.y_label, c.log_y);
  const size_t nc = std::max<size_t>(1, c.categories.size()), ng = std::max<size_t>(1, c.groups.size());
  const double cw = (x1 - x0) / static_cast<double>(nc), bw = cw * 0.8 / static_cast<double>(ng);
  for (size_t gi = 0; gi < c.groups.size(); ++gi) {
    const auto& g = c.groups[gi];
    o << "<g class=\"series\" data-name=\"" << escapeXml(g.name) << "\" fill=\"" << g.color << "\">";
    for (size_t k = 0; k < c.categories.size() && k < g.values.size(); ++k) {
      const double v = g.values[k], tv = ty(v);
      if (!std::isfinite(tv)) continue;
      const bool hl = k < g.highlight.size() && g.highlight[k];
      const double x = x0 + cw * static_cast<double>(k) + cw * 0.1 + bw * static_cast<double>(gi);
      const double top = c.log_y ? py(tv) : py(std::max(v, 0.0)), bot = c.log_y ? py(ylo) : py(std::min(v, 0.0));
      char value[32];
      std::snprintf(value, sizeof value, "%.3g", v);
      o << "<rect x=\"" << num(x) << "\" y=\"" << num(top) << "\" width=\"" << num(bw) << "\" height=\""
        << num(bot - top) << "\"" << (hl ? " class=\"flagged\" stroke=\"#d00\" stroke-width=\"2\"" : "")
        << "><title>"
        << escapeXml(c.categories[k] + " — " + g.name + ": " + (c.log_y ? value : tickLabel(v, ystep / 100)))
        << (hl ? c.highlight_note : "") << "</title></rect>";  // raw text (batch pages rely on it)
    }
    o << "</g>";
  }
  o << "<g font-size=\"10\">";
  for (size_t k = 0; k < c.categories.size(); ++k) {
    const bool hl = k < c.category_highlight.size() && c.category_highlight[k];
    const double x = x0 + cw * (static_cast<double>(k) + 0.5);
    o << "<text transform=\"translate(" << num(x + 3) << "," << num(y0 + 8) << ") rotate(-45)\" text-anchor=\"end\""
      << (hl ? " fill=\"#d00\" font-weight=\"bold\"" : " fill=\"#333\"") << ">" << escapeXml(c.categories[k])
      << "</text>";
  }
  o << "</g>";
  drawLegend(o, legend, W, plot_h + label_h + kLegendRow * 0.5);
  o << "</svg>";
  return o.str();
}

}  // namespace sinew::report::svg
