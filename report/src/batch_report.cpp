// OUT/report.html of `sinew batch` / `sinew report`: a self-contained page
// (inline CSS, SVG and one small script, no network) with the summary table
// and charts drawn by svg_chart.cpp from the files in OUT/.
#include <sinew/batch/records.hpp>
#include <sinew/report/errors.hpp>
#include <sinew/report/svg_chart.hpp>
#include <sinew/report/batch_report.hpp>
#include <sinew/models/io.hpp>

#include "batch_report_internal.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include <unistd.h>

namespace sinew::report {

namespace fs = std::filesystem;
using detail::ReportTrial;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMomentArmMin = 1e-3;  // [m]: a muscle "crosses" a coordinate above 1 mm (any trial)
constexpr double kAngleBin = 2.0;       // [deg] bin width of the moment-arm curves
const double kNaN = std::numeric_limits<double>::quiet_NaN();

// One value per trial frame: (time, value) of trial `rt`; empty if the trial lacks the data.
using Extract = std::function<bool(const ReportTrial& rt, std::vector<double>& x, std::vector<double>& y)>;

// Trials overlaid (thin, coloured by trial) + mean (black) ± 1 SD band (grey) on
// the time grid of the first trial with data (others interpolated linearly).
svg::LineChart overlayChart(const std::vector<ReportTrial>& trials, const std::string& kind, const std::string& title,
                            const std::string& y_label, const Extract& get, bool zero_line,
                            double floor = -std::numeric_limits<double>::infinity(),
                            double ceiling = std::numeric_limits<double>::infinity()) {
  svg::LineChart c;
  c.kind = kind;
  c.title = title;
  c.x_label = "time [s]";
  c.y_label = y_label;
  c.zero_line = zero_line;
  std::vector<double> grid;
  std::vector<std::vector<double>> on_grid;
  for (size_t i = 0; i < trials.size(); ++i) {
    svg::LineSeries s;
    if (!trials[i].has_data || !get(trials[i], s.x, s.y) || s.x.empty()) continue;
    s.name = trials[i].result.trial.id;
    s.color = svg::paletteColor(i);
    s.width = 1.0;
    s.opacity = 0.6;
    s.in_legend = false;
    if (grid.empty()) grid = s.x;
    models::Storage tmp;  // resample onto the grid
    tmp.time = s.x;
    for (double v : s.y) tmp.data.push_back({v});
    std::vector<double> g(grid.size());
    for (size_t k = 0; k < grid.size(); ++k) g[k] = detail::sampleAt(tmp, 0, grid[k]);
    on_grid.push_back(std::move(g));
    c.series.push_back(std::move(s));
  }
  const size_t n = c.series.size();
  if (n == 0) return c;
  svg::LineSeries mean{"mean of " + std::to_string(n) + " trial" + (n > 1 ? "s" : ""), grid, {}, "#000", 2.2};
  svg::Band band{"mean ± 1 SD", grid, {}, {}, "#777", 0.28};
  for (size_t k = 0; k < grid.size(); ++k) {
    double sum = 0, sq = 0;
    int m = 0;
    for (const auto& g : on_grid)
      if (std::isfinite(g[k])) sum += g[k], ++m;
    const double mu = m ? sum / m : kNaN;
    for (const auto& g : on_grid)
      if (std::isfinite(g[k])) sq += (g[k] - mu) * (g[k] - mu);
    const double sd = m > 1 ? std::sqrt(sq / (m - 1)) : 0;  // sample SD
    mean.y.push_back(mu);
    // Clipped to the quantity's range (activations in [0, 1], |F| >= 0): a band
    // below zero draws values that cannot occur (issue 23).
    band.lo.push_back(std::max(mu - sd, floor));
    band.hi.push_back(std::min(mu + sd, ceiling));
  }
  if (n > 1) c.bands.push_back(std::move(band));
  c.series.push_back(std::move(mean));
  c.legend_note = "thin lines: one per trial (colours as in the trial key; hover for the id)";
  return c;
}

// Reaction labels <prefix>_fx ... in the first trial with data.
std::vector<std::string> reactionPrefixes(const std::vector<ReportTrial>& trials) {
  for (const auto& t : trials) {
    if (!t.has_data) continue;
    std::vector<std::string> p;
    for (const auto& l : t.reactions.labels)
      if (l.size() > 3 && l.compare(l.size() - 3, 3, "_fx") == 0) p.push_back(l.substr(0, l.size() - 3));
    return p;
  }
  return {};
}

// "r_elbow_on_r_ulna_radius_hand_in_ground" -> "r_elbow (on r_ulna_radius_hand, in ground)".
std::string reactionTitle(const std::string& p) {
  const size_t on = p.find("_on_"), in = p.rfind("_in_");
  if (on == std::string::npos || in == std::string::npos || in < on) return p;
  return p.substr(0, on) + " (on " + p.substr(on + 4, in - on - 4) + ", in " + p.substr(in + 4) + ")";
}

std::string inFrame(const std::string& p) {
  const size_t in = p.rfind("_in_");
  return in == std::string::npos ? "" : p.substr(in + 4);
}

void reactionSection(std::ostringstream& o, const std::vector<ReportTrial>& trials) {
  o << "<h2 id=\"reactions\">Joint reaction forces vs time</h2>\n<p class=\"note\">Force the parent applies on the "
       "child body at the joint centre (OpenSim JointReaction semantics), with the static-optimization muscle "
       "forces; components expressed in the named frame. Black: mean over trials, grey band: ± 1 SD "
       "(sample), thin lines: individual trials.</p>\n";
  for (const auto& p : reactionPrefixes(trials)) {
    o << "<h3>" << svg::escapeXml(reactionTitle(p)) << "</h3>\n<div class=\"grid\">\n";
    const std::string frame = inFrame(p);
    o << svg::renderLineChart(overlayChart(
             trials, "reaction", reactionTitle(p) + ": |F|", "resultant force |F| [N]",
             [&](const ReportTrial& t, std::vector<double>& x, std::vector<double>& y) {
               const int c = t.reactions.columnIndex(p + "_fx");
               if (c < 0) return false;
               x = t.reactions.time;
               for (const auto& row : t.reactions.data)
                 y.push_back(std::sqrt(row[c] * row[c] + row[c + 1] * row[c + 1] + row[c + 2] * row[c + 2]));
               return true;
             },
             false, 0.0))
      << "\n";
    for (const char* comp : {"fx", "fy", "fz"}) {
      o << svg::renderLineChart(overlayChart(
               trials, "reaction", reactionTitle(p) + ": " + comp,
               std::string("F") + comp[1] + " (" + frame + " " + static_cast<char>(comp[1] - 32) + ") [N]",
               [&](const ReportTrial& t, std::vector<double>& x, std::vector<double>& y) {
                 const int c = t.reactions.columnIndex(p + "_" + comp);
                 if (c < 0) return false;
                 x = t.reactions.time;
                 for (const auto& row : t.reactions.data) y.push_back(row[c]);
                 return true;
               },
               true))
        << "\n";
    }
    o << "</div>\n";
  }
}

void peakSection(std::ostringstream& o, const std::vector<ReportTrial>& trials) {
  svg::BarChart c;
  c.kind = "peak";
  c.title = "Peak resultant reaction force per trial";
  c.y_label = "peak |F| [N]";
  c.legend_note = "red outline / red trial name: max |reserve| > 10 % of the peak joint moment";
  std::vector<std::string> joints;  // reaction labels, first-seen order
  for (const auto& t : trials)
    for (const auto& j : t.result.joints)
      if (std::find(joints.begin(), joints.end(), j.reaction) == joints.end()) joints.push_back(j.reaction);
  for (size_t g = 0; g < joints.size(); ++g) c.groups.push_back({reactionTitle(joints[g]), svg::paletteColor(g), {}, {}});
  for (const auto& t : trials) {
    if (t.result.status == TrialResult::Status::Failed) continue;
    c.categories.push_back(t.result.trial.id);
    bool any = false;
    for (size_t g = 0; g < joints.size(); ++g) {
      double v = kNaN;
      bool flag = false;
      for (const auto& j : t.result.joints)
        if (j.reaction == joints[g]) v = j.peak_force, flag = j.reserve_flag;
      c.groups[g].values.push_back(v);
      c.groups[g].highlight.push_back(flag);
      any = any || flag;
    }
    c.category_highlight.push_back(any);
  }
  // ~14 px per bar, within a 640..1220 px wide chart (fits a 1280 px window).
  c.width = std::clamp(90 + 14 * static_cast<int>(c.categories.size() * std::max<size_t>(1, joints.size())), 640, 1220);
  o << "<h2 id=\"peaks\">Peak reaction force per trial</h2>\n" << svg::renderBarChart(c) << "\n";
}

void activationSection(std::ostringstream& o, const std::vector<ReportTrial>& trials) {
  std::vector<std::string> muscles;
  for (const auto& t : trials)
    if (t.has_data && !t.activation.labels.empty()) {
      for (const auto& l : t.activation.labels)  // muscles only (reserve actuators are not in MuscleAnalysis)
        if (t.muscles.empty() || std::find(t.muscles.begin(), t.muscles.end(), l) != t.muscles.end())
          muscles.push_back(l);
      break;
    }
  o << "<h2 id=\"activations\">Muscle activations (static optimization)</h2>\n";
  if (muscles.empty()) {
    o << "<p class=\"note\">No static-optimization activations in the trial outputs.</p>\n";
    return;
  }
  o << "<div class=\"grid\">\n";
  for (const auto& m : muscles)
    o << svg::renderLineChart(overlayChart(
             trials, "activation", m, "activation [0–1]",
             [&](const ReportTrial& t, std::vector<double>& x, std::vector<double>& y) {
               const int c = t.activation.columnIndex(m);
               if (c < 0) return false;
               x = t.activation.time;
               for (const auto& row : t.activation.data) y.push_back(row[c]);
               return true;
             },
             false, 0.0, 1.0))
      << "\n";
  o << "</div>\n";
}

// Per coordinate: moment arm of each crossing muscle vs the coordinate value, pooled
// over trials in 2° bins: line = bin mean, band = bin min..max (spread from the other
// coordinates, e.g. shoulder elevation for the biarticular muscles).
void momentArmSection(std::ostringstream& o, const std::vector<ReportTrial>& trials) {
  std::vector<std::string> coords;
  for (const auto& t : trials)
    for (const auto& s : t.moment_arms)
      if (std::find(coords.begin(), coords.end(), s.name) == coords.end()) coords.push_back(s.name);
  o << "<h2 id=\"momentarms\">Moment arms vs joint angle</h2>\n<p class=\"note\">Exact NGV moment arms "
       "r = −dL/dq from the trials, against the coordinate value of the motion file, pooled over all trials in "
    << kAngleBin << "° bins: line = bin mean, band = bin min–max (spread due to the other coordinates). "
       "Muscles with |r| &gt; 1 mm.</p>\n<div class=\"grid\">\n";
  for (const auto& coord : coords) {
    // muscle -> bin -> values [cm]
    std::map<std::string, std::map<long, std::vector<double>>> bins;
    std::vector<std::string> order;
    for (const auto& t : trials) {
      const int qc = t.motion.columnIndex(coord);
      for (const auto& s : t.moment_arms) {
        if (s.name != coord || qc < 0) continue;
        for (size_t mi = 0; mi < s.labels.size(); ++mi) {
          double mx = 0;
          for (const auto& row : s.data) mx = std::max(mx, std::abs(row[mi]));
          if (mx <= kMomentArmMin && !bins.count(s.labels[mi])) continue;
          if (std::find(order.begin(), order.end(), s.labels[mi]) == order.end()) order.push_back(s.labels[mi]);
          for (size_t k = 0; k < s.time.size(); ++k) {
            double q = detail::sampleAt(t.motion, qc, s.time[k]);
            if (!std::isfinite(q)) continue;
            if (!t.motion_in_degrees) q *= 180 / kPi;
            bins[s.labels[mi]][std::lround(std::floor(q / kAngleBin))].push_back(100 * s.data[k][mi]);
          }
        }
      }
    }
    svg::LineChart c;
    c.kind = "momentarm";
    c.title = "Moment arms about " + coord;
    c.x_label = coord + " [deg]";
    c.y_label = "moment arm [cm]";
    c.zero_line = true;
    for (size_t m = 0; m < order.size(); ++m) {
      svg::LineSeries s{order[m], {}, {}, svg::paletteColor(m), 1.8};
      // Muscles of one group often share a moment arm (the triceps heads): dashes
      // and markers keep every curve and legend entry visible where lines coincide.
      s.dashed = m % 2 == 1;
      s.marker = m % 3 == 2 ? 2.2 : 0;
      svg::Band b{order[m] + " min–max", {}, {}, {}, svg::paletteColor(m), 0.18};
      for (const auto& [bin, v] : bins[order[m]]) {
        double sum = 0;
        for (double x : v) sum += x;
        const double x = (static_cast<double>(bin) + 0.5) * kAngleBin;
        s.x.push_back(x);
        s.y.push_back(sum / static_cast<double>(v.size()));
        b.x.push_back(x);
        b.lo.push_back(*std::min_element(v.begin(), v.end()));
        b.hi.push_back(*std::max_element(v.begin(), v.end()));
      }
      c.bands.push_back(std::move(b));
      c.series.push_back(std::move(s));
    }
    c.width = 620;
    c.height = 330;
    o << svg::renderLineChart(c) << "\n";
  }
  o << "</div>\n";
}

}  // namespace

std::string writeBatchReport(const std::string& out_dir) {
  const fs::path dst = fs::path(out_dir) / "report.html";
  models::writeTextFileAtomically(dst.string(),
                                  renderBatchReport(out_dir, (fs::path(out_dir) / "summary.json").string()));
  return dst.string();
}

std::string renderBatchReport(const std::string& out_dir, const std::string& summary_json) {
  const fs::path out(out_dir);
  const std::vector<ReportTrial> trials = detail::readReportTrials(out, summary_json);
  std::ostringstream charts;
  peakSection(charts, trials);
  reactionSection(charts, trials);
  activationSection(charts, trials);
  momentArmSection(charts, trials);
  return detail::renderPage(trials, charts.str());
}

}  // namespace sinew::report
