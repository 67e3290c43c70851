// OUT/report.html of `sinew calibrate` (see calibrate_report.hpp): charts and
// page assembly; tables, style and check script in calibrate_report_page.cpp.
#include <sinew/report/calibration_report.hpp>
#include <sinew/report/errors.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/json_read.hpp>

#include <sinew/report/svg_chart.hpp>

#include "calibration_report_data.hpp"
#include "calibration_report_internal.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace sinew::report {

namespace fs = std::filesystem;
using nlohmann::json;
using namespace calib_detail;

namespace {

const double kNaN = std::numeric_limits<double>::quiet_NaN();

// Series style of one cost-history run: the best run black; --compare-gradients
// runs coloured by algorithm (LM blue, dogleg orange), numeric Jacobian dashed.
svg::LineSeries historyStyle(const HistoryRun& r) {
  svg::LineSeries s;
  const bool best = r.run == "best";
  const bool lm = r.algorithm.find("levenberg") != std::string::npos || r.algorithm == "lm";
  s.name = best ? "best run (" + r.algorithm + ", " + r.gradient + ")"
                : std::string(lm ? "LM" : r.algorithm) + ", " + r.gradient + " Jacobian";
  s.color = best ? "#000000" : lm ? "#0072b2" : "#e69f00";
  s.width = best ? 2.0 : 1.2;
  s.opacity = best ? 1.0 : 0.75;
  s.dashed = !best && r.gradient == "numeric";
  return s;
}

void historyCharts(std::ostringstream& o, const std::string& muscle, const std::vector<HistoryRun>& runs) {
  svg::LineChart by_it, by_fe;
  by_it.kind = "cost_iteration";
  by_it.title = muscle + ": cost vs iteration";
  by_it.x_label = "iteration";
  by_fe.kind = "cost_fevals";
  by_fe.title = muscle + ": cost vs function evaluations";
  by_fe.x_label = "cost-function evaluations (cumulative)";
  by_it.y_label = by_fe.y_label = "J [mm²] (log)";
  by_it.log_y = by_fe.log_y = true;
  // The best run's solves (its start, then the polish from its end point) are
  // recorded one after the other: joined into one curve, iterations and
  // evaluations counted on.
  std::vector<HistoryRun> mine;
  int best_segments = 0;
  for (const auto& r : runs) {
    if (r.muscle != muscle) continue;
    const bool best = r.run == "best";
    auto prev = std::find_if(mine.begin(), mine.end(), [](const HistoryRun& m) { return m.run == "best"; });
    if (!best || prev == mine.end() || prev->iteration.empty()) {
      mine.push_back(r);
      best_segments += best;
      continue;
    }
    ++best_segments;
    const double it0 = prev->iteration.back(), fe0 = prev->fevals.back(), t0 = prev->time_s.back();
    for (size_t k = 0; k < r.iteration.size(); ++k) {
      prev->iteration.push_back(it0 + r.iteration[k]);
      prev->cost_mm2.push_back(r.cost_mm2[k]);
      prev->fevals.push_back(fe0 + r.fevals[k]);
      prev->time_s.push_back(t0 + r.time_s[k]);
    }
  }
  // With --compare-gradients runs the two charts show those (Chen2025 Figs. 2-4:
  // same starts, LM / dogleg x analytic / numeric) and the best run, whose polish
  // runs to 1000s of iterations, gets a chart of its own.
  const bool compare = std::any_of(mine.begin(), mine.end(), [](const HistoryRun& r) { return r.run != "best"; });
  svg::LineChart best = by_it;
  best.kind = "cost_best";
  best.title = muscle + ": best run, cost vs iteration";
  best.x_label = "iteration";
  std::vector<std::string> seen;
  for (const auto& r : mine) {
    const bool is_best = r.run == "best";
    svg::LineSeries s = historyStyle(r);
    s.in_legend = std::find(seen.begin(), seen.end(), s.name) == seen.end();
    if (s.in_legend) seen.push_back(s.name);
    svg::LineSeries f = s;
    s.name += is_best ? "" : ", start " + r.start;
    f.name = s.name;
    s.x = r.iteration;
    s.y = r.cost_mm2;
    f.x = r.fevals;
    f.y = r.cost_mm2;
    if (compare && is_best) {
      best.series.push_back(std::move(s));
      continue;
    }
    by_it.series.push_back(std::move(s));
    by_fe.series.push_back(std::move(f));
  }
  const std::string joined =
      best_segments > 1 ? std::to_string(best_segments) + " solves joined (start, then polish)" : "";
  if (compare) {
    by_it.title = muscle + ": --compare-gradients, cost vs iteration";
    by_fe.title = muscle + ": --compare-gradients, cost vs evaluations";
    by_it.legend_note = by_fe.legend_note = "same initial points for every variant";
    best.legend_note = joined;
  } else if (!joined.empty()) {
    by_it.legend_note = by_fe.legend_note = "best run: " + joined;
  }
  o << svg::renderLineChart(by_it) << "\n" << svg::renderLineChart(by_fe) << "\n";
  if (compare) o << svg::renderLineChart(best) << "\n";
}

// Moment arm vs the coordinate's value at the validation configurations: target,
// obstacle-set model, engine on the calibrated .osim (markers: the configurations
// differ in the other coordinates too).
void momentArmChart(std::ostringstream& o, const std::string& muscle, const std::string& coord,
                    const MomentArmTable& t) {
  svg::LineChart c;
  c.kind = "momentarm";
  c.title = muscle + ": moment arm about " + coord;
  const int qc = t.qColumn(coord);
  c.x_label = coord + (qc >= 0 ? " [" + t.qUnit(qc) + "]" : "");
  c.y_label = "moment arm [mm]";
  c.zero_line = true;
  c.legend_note = "validation configurations";
  svg::LineSeries tgt{"target", {}, {}, "#000000", 1.3};
  tgt.marker = 4.2;
  tgt.hollow = true;
  tgt.line = false;
  svg::LineSeries mod{"obstacle-set model (calibrated)", {}, {}, "#0072b2", 1.0};
  mod.marker = 2.6;
  mod.line = false;
  svg::LineSeries eng{"engine (NGV) on calibrated .osim", {}, {}, "#d55e00", 1.0};
  eng.marker = 1.8;
  eng.line = false;
  for (const auto& r : t.rows) {
    if (r.muscle != muscle || r.coordinate != coord || r.set != "validation" || qc < 0) continue;
    const double x = r.q[static_cast<size_t>(qc)];
    tgt.x.push_back(x), tgt.y.push_back(r.target_mm);
    mod.x.push_back(x), mod.y.push_back(r.model_mm);
    eng.x.push_back(x), eng.y.push_back(r.engine_mm);
  }
  c.series.push_back(std::move(tgt));
  if (std::any_of(mod.y.begin(), mod.y.end(), [](double v) { return std::isfinite(v); }))
    c.series.push_back(std::move(mod));
  if (std::any_of(eng.y.begin(), eng.y.end(), [](double v) { return std::isfinite(v); }))
    c.series.push_back(std::move(eng));
  o << svg::renderLineChart(c) << "\n";
}

void validationCharts(std::ostringstream& o, const std::vector<ArmError>& arms, bool have_csv) {
  auto chart = [&](const char* kind, const std::string& title, bool use_max) {
    svg::BarChart c;
    c.kind = kind;
    c.title = title;
    c.y_label = "error [mm] (log)";
    c.log_y = true;
    c.highlight_note = " (> 1 mm)";
    c.legend_note = "red outline: > 1 mm";
    svg::BarGroup model{"obstacle-set model", "#0072b2", {}, {}}, eng{"engine (NGV) on calibrated .osim", "#d55e00",
                                                                        {}, {}};
    bool any_engine = false;
    for (const auto& a : arms) {
      c.categories.push_back(a.muscle + " / " + a.coordinate);
      const double m = use_max ? a.model_max : a.model_mean, e = use_max ? a.engine_max : a.engine_mean;
      model.values.push_back(m);
      model.highlight.push_back(m > kReportFlagMm);
      eng.values.push_back(e);
      eng.highlight.push_back(e > kReportFlagMm);
      any_engine = any_engine || std::isfinite(e);
    }
    c.groups.push_back(std::move(model));
    if (any_engine) c.groups.push_back(std::move(eng));
    c.width = std::clamp(100 + 52 * static_cast<int>(arms.size()), 420, 1220);  // two side by side up to ~11 arms
    c.height = 300;
    o << svg::renderBarChart(c) << "\n";
  };
  o << "<div class=\"grid\">\n";
  chart("validation_mean", "Validation: mean |error| per moment arm (Eq. 17)", false);
  if (have_csv) chart("validation_max", "Validation: max |error| over the configurations", true);
  o << "</div>\n";
}

}  // namespace

std::string renderCalibrationReport(const std::string& out_dir) {
  const fs::path out(out_dir);
  const fs::path jf = out / "calibration.json";
  std::ifstream is(jf);
  if (!is) throw ReportError(jf.string() + ": cannot open (expected the output of sinew calibrate)");
  json j;
  try {
    j = models::readJsonFile(jf.string());  // bounded depth
  } catch (const models::ParseError& e) {
    throw ReportError(e.what());
  }
  if (!j.is_object() || !j.contains("muscles") || !j["muscles"].is_array())
    throw ReportError(jf.string() + ": expected an object with a \"muscles\" array");
  bool have_history = false;
  std::vector<HistoryRun> runs = readCostHistory(out / "cost_history.csv", &have_history);
  if (!have_history)  // calibration.json keeps the best run: [iteration, cost, fevals, time]
    for (const auto& m : j["muscles"]) {
      if (!m.contains("history") || !m["history"].is_array()) continue;
      HistoryRun r{jsonString(m, "muscle"), "best", jsonString(j, "algorithm"), jsonString(j, "gradient"), "", {}, {},
                   {}, {}};
      for (const auto& h : m["history"])
        if (h.is_array() && h.size() >= 3) {
          r.iteration.push_back(h[0].get<double>());
          r.cost_mm2.push_back(h[1].get<double>());
          r.fevals.push_back(h[2].get<double>());
          r.time_s.push_back(h.size() > 3 ? h[3].get<double>() : kNaN);
        }
      runs.push_back(std::move(r));
    }
  const MomentArmTable ma = readMomentArms(out / "moment_arms.csv");
  const std::vector<ArmError> arms = armErrors(j, ma);

  std::ostringstream body, sections;
  body << "<h2 id=\"validation\">Validation errors per moment arm</h2>\n<p class=\"note\">Held-out configurations. "
          "Obstacle-set model: the non-smooth method at the calibrated parameters (Chen2025 Eq. 17: mean |error| "
          "over the configurations per moment arm); engine: NGV moment arms of the written calibrated .osim. "
          "Log scale.</p>\n";
  if (arms.empty())
    body << "<p class=\"note\">No validation data (run sinew calibrate with --validate).</p>\n";
  else
    validationCharts(body, arms, ma.present);
  for (const auto& m : j["muscles"]) {
    const std::string name = jsonString(m, "muscle");
    sections << "<div class=\"muscle\" data-muscle=\"" << svg::escapeXml(name) << "\">\n<h2 id=\"m-"
         << svg::escapeXml(name) << "\">" << svg::escapeXml(name) << "</h2>\n" << muscleNote(m) << "<div class=\"grid\">\n";
    historyCharts(sections, name, runs);
    if (ma.present && m.contains("coordinates") && m["coordinates"].is_array())
      for (const auto& c : m["coordinates"]) momentArmChart(sections, name, c.get<std::string>(), ma);
    sections << "</div>\n";
    if (!ma.present)
      sections << "<p class=\"note\">Moment arm vs joint angle: no moment_arms.csv in the output directory.</p>\n";
    sections << "</div>\n";
  }
  return renderPage(j, arms, ma.present, have_history, body.str(), sections.str());
}

std::string writeCalibrationReport(const std::string& out_dir) {
  const std::string page = renderCalibrationReport(out_dir);
  const fs::path dst = fs::path(out_dir) / "report.html";
  models::writeTextFileAtomically(dst.string(), page);
  return dst.string();
}

}  // namespace sinew::report
