// The HTML around the calibration report's charts: header, red box of moment
// arms over 1 mm, Table-I summary (Chen2025 Table I), per-muscle table,
// gradient comparison, and the script that writes <pre id="sinew-check">
// (charts and series per chart kind, counted from the rendered page).
#include <sinew/report/svg_chart.hpp>

#include <sinew/report/calibration_report.hpp>
#include "calibration_report_internal.hpp"
#include "page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>

namespace sinew::report::calib_detail {

namespace {

using nlohmann::json;
using sinew::report::svg::escapeXml;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

double num(const json& j, const char* key) {
  if (!j.is_object()) return kNaN;
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : kNaN;
}

std::string fmt(const char* f, double v) {
  if (!std::isfinite(v)) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, v + 0.0);  // + 0.0: no "-0"
  if (b[0] == '-' && std::strspn(b + 1, "0.") == std::strlen(b + 1)) return b + 1;
  return b;
}
std::string g3(double v) { return fmt("%.3g", v); }

std::string count(const json& j, const char* key) {
  const double v = num(j, key);
  return std::isfinite(v) ? std::to_string(static_cast<long>(v)) : "–";
}

const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:18px 26px;color:#222;max-width:1500px}
h1{font-size:22px;margin:0 0 4px} h2{font-size:18px;margin:26px 0 6px;border-bottom:1px solid #ccc}
.note{color:#555;font-size:13px;max-width:1100px}
.grid{display:flex;flex-wrap:wrap;gap:10px}
svg.chart{border:1px solid #ddd;background:#fff}
table{border-collapse:collapse;font-size:12px;margin:4px 0}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right;white-space:nowrap}
th{background:#f1f1f1} td.l{text-align:left} td.w{white-space:normal;min-width:130px;max-width:220px}
.tablebox{max-width:100%;overflow-x:auto}
td.flag{background:#ffd6d6;color:#a00;font-weight:bold}
.flags{background:#fff4f4;border:2px solid #d33;padding:6px 10px;font-size:13px;max-width:1100px;margin:8px 0}
.ok{background:#f2fbf2;border:1px solid #8c8;padding:6px 10px;font-size:13px;max-width:1100px;margin:8px 0}
.stats{font-size:14px}
</style>
)";

// Counts what was drawn: charts, series per chart kind, muscle sections, red-box
// entries, table rows.
const char* kCheckCounts = R"(  ['cost_iteration', 'cost_fevals', 'cost_best', 'momentarm', 'validation_mean', 'validation_max'].forEach(function(k){
    kinds[k] = {charts: 0, series: [0]};
  });
  var charts = document.querySelectorAll('svg.chart');
  charts.forEach(function(s){
    var k = s.getAttribute('data-kind');
    var e = kinds[k] || (kinds[k] = {charts: 0, series: []});
    if (e.charts++ === 0) e.series = [];
    e.series.push(s.querySelectorAll('g.series').length);
  });
  function same(a){ return a.every(function(v){ return v === a[0]; }) ? a[0] : a; }
  out.charts = charts.length;
  out.series = document.querySelectorAll('svg.chart g.series').length;
  Object.keys(kinds).sort().forEach(function(k){
    out[k + '_charts'] = kinds[k].charts;
    out[k + '_series'] = same(kinds[k].series);
  });
  out.muscles = document.querySelectorAll('div.muscle[data-muscle]').length;
  out.flagged = document.querySelectorAll('#flags li').length;
  out.flagged_bars = document.querySelectorAll('svg.chart rect.flagged').length;
  out.table1_rows = document.querySelectorAll('#table1 tbody tr').length;
  out.muscle_rows = document.querySelectorAll('#permuscle tbody tr').length;
  out.comparison_rows = document.querySelectorAll('#comparison tbody tr').length;
  out.moment_arm_points = document.querySelectorAll('svg.chart[data-kind="momentarm"] g.series circle').length;
)";

bool hasComparison(const json& j) {
  for (const auto& m : j["muscles"])
    if (m.contains("gradient_comparison") && m["gradient_comparison"].is_array() && !m["gradient_comparison"].empty())
      return true;
  return false;
}

std::string noiseText(const json& j) {
  const json& n = j.contains("noise") ? j["noise"] : json::object();
  const double rel = num(n, "relative"), abs_mm = num(n, "absolute_mm");
  if (!(rel > 0) && !(abs_mm > 0)) return "noise-free";
  return "noisy ±" + fmt("%.3g", 100 * (std::isfinite(rel) ? rel : 0)) + " % + ±" +
         fmt("%.3g", std::isfinite(abs_mm) ? abs_mm : 0) + " mm";
}

std::string methodText(const json& j) {
  const std::string m = jsonString(j, "method");
  return m.empty() ? "obstacle-set" : m;
}

void flagBox(std::ostringstream& o, const std::vector<ArmError>& arms, bool have_ma) {
  std::ostringstream li;
  for (const auto& a : arms) {
    const double m = have_ma ? a.model_max : a.model_mean, e = have_ma ? a.engine_max : a.engine_mean;
    if (!(m > kReportFlagMm) && !(e > kReportFlagMm)) continue;
    li << "<li><b>" << escapeXml(a.muscle + " / " + a.coordinate) << "</b>: obstacle-set model "
       << (have_ma ? "max " + g3(a.model_max) + " mm, " : "") << "mean " << g3(a.model_mean) << " mm; engine "
       << (have_ma ? "max " + g3(a.engine_max) + " mm, " : "") << "mean " << g3(a.engine_mean) << " mm</li>";
  }
  const std::string crit = have_ma ? "max |error| over the validation configurations"
                                   : "Eq. (17) mean |error| (no moment_arms.csv: per-configuration maxima unknown)";
  if (li.str().empty()) {
    if (!arms.empty())
      o << "<div class=\"ok\">All " << arms.size() << " moment arms within " << g3(kReportFlagMm) << " mm (" << crit
        << ", obstacle-set model and engine).</div>\n";
    return;
  }
  o << "<div class=\"flags\" id=\"flags\"><b>Moment arms with validation error &gt; " << g3(kReportFlagMm)
    << " mm</b> (" << crit << ", obstacle-set model or engine):<ul>" << li.str() << "</ul></div>\n";
}

void table1(std::ostringstream& o, const json& j) {
  int smin = 1 << 30, smax = 0;
  for (const auto& m : j["muscles"]) {
    const double s = num(m, "starts_run");
    if (std::isfinite(s)) smin = std::min(smin, static_cast<int>(s)), smax = std::max(smax, static_cast<int>(s));
  }
  const std::string starts = smax == 0 ? "–" : smin == smax ? std::to_string(smin)
                                                             : std::to_string(smin) + "–" + std::to_string(smax);
  const json& t = j.contains("time_s") ? j["time_s"] : json::object();
  o << "<h2 id=\"summary\">Summary (Chen2025 Table I style)</h2>\n<p class=\"note\">Serial = time summed over "
       "all solves, parallel = wall time of the multi-start (" << count(j, "jobs") << " threads). Validation "
       "statistics over the moment arms' Eq. (17) errors (each: mean |error| over the held-out configurations); "
       "&gt; 5 mm / &gt; 10 mm count moment arms.</p>\n<div class=\"tablebox\"><table id=\"table1\"><thead><tr><th>validated model</th>"
       "<th>Param. struct.</th><th>Calib. data</th><th>starts per muscle</th><th>serial [s]</th><th>parallel [s]</th>"
       "<th>median [mm]</th><th>95-pct [mm]</th><th>max [mm]</th><th>&gt; 5 mm</th><th>&gt; 10 mm</th>"
       "<th>moment arms</th></tr></thead><tbody>\n";
  const std::pair<const char*, std::string> rows[] = {
      {"validation", methodText(j) == "obstacle-set" ? "obstacle-set model (non-smooth)" : methodText(j) + " model"}, {"engine_validation", "engine (NGV) on calibrated .osim"}};
  for (const auto& [key, label] : rows) {
    if (!j.contains(key)) continue;
    const json& v = j[key];
    o << "<tr><td class=\"l\">" << escapeXml(label) << "</td><td class=\"l\">" << escapeXml(jsonString(j, "structure"))
      << "</td><td class=\"l\">" << noiseText(j) << "</td><td>" << starts << "</td><td>" << fmt("%.1f", num(t, "cpu"))
      << "</td><td>" << fmt("%.1f", num(t, "wall")) << "</td><td>" << g3(num(v, "median")) << "</td><td>"
      << g3(num(v, "p95")) << "</td><td" << (num(v, "max") > kReportFlagMm ? " class=\"flag\"" : "") << ">"
      << g3(num(v, "max")) << "</td><td>" << count(v, "count_over_5mm") << "</td><td>" << count(v, "count_over_10mm")
      << "</td><td>" << count(v, "moment_arms") << "</td></tr>\n";
  }
  o << "</tbody></table></div>\n";
  if (!j.contains("validation")) o << "<p class=\"note\">No validation set (--validate) in this run.</p>\n";
}

void muscleTable(std::ostringstream& o, const json& j, const std::vector<ArmError>& arms, bool have_ma) {
  o << "<h2 id=\"muscles\">Per muscle</h2>\n<div class=\"tablebox\"><table id=\"permuscle\"><thead><tr><th>muscle</th><th>dim(p)</th>"
       "<th>N config.</th><th>moment arms</th><th>starts run / avail.</th><th>stage</th>"
       "<th>iterations</th><th>J [mm²]</th><th>J/(N m) [mm²]</th><th>wall [s]</th><th>CPU [s]</th>"
       "<th>termination</th><th>Eq. 17 model [mm]</th><th>Eq. 17 engine [mm]</th>"
    << (have_ma ? "<th>max |error| model / engine [mm]</th>" : "") << "</tr></thead><tbody>\n";
  for (const auto& m : j["muscles"]) {
    const std::string name = jsonString(m, "muscle");
    std::ostringstream val, eng, mx;
    bool flag = false;
    for (const auto& a : arms) {
      if (a.muscle != name) continue;
      const std::string sep = val.str().empty() ? "" : "; ";
      val << sep << escapeXml(a.coordinate) << " " << g3(a.model_mean);
      eng << sep << escapeXml(a.coordinate) << " " << g3(a.engine_mean);
      mx << sep << escapeXml(a.coordinate) << " " << g3(a.model_max) << " / " << g3(a.engine_max);
      flag = flag || (have_ma ? std::max(a.model_max, a.engine_max) : std::max(a.model_mean, a.engine_mean)) >
                         kReportFlagMm;
    }
    const size_t ncoord = m.contains("coordinates") && m["coordinates"].is_array() ? m["coordinates"].size() : 0;
    o << "<tr><td class=\"l\"><a href=\"#m-" << escapeXml(name) << "\">" << escapeXml(name) << "</a></td><td>"
      << count(m, "dim") << "</td><td>" << count(m, "configurations") << "</td><td>" << ncoord << "</td><td>"
      << count(m, "starts_run") << " / " << count(m, "starts_available") << "</td><td>" << count(m, "stage")
      << "</td><td>" << count(m, "iterations") << "</td><td>" << g3(num(m, "cost_mm2")) << "</td><td>"
      << g3(num(m, "normalized_cost_mm2")) << "</td><td>" << fmt("%.2f", num(m, "wall_s")) << "</td><td>"
      << fmt("%.2f", num(m, "cpu_s")) << "</td><td class=\"l\">" << escapeXml(jsonString(m, "termination"))
      << "</td><td class=\"l w" << (flag ? " flag" : "") << "\">" << (val.str().empty() ? "–" : val.str())
      << "</td><td class=\"l w\">" << (eng.str().empty() ? "–" : eng.str()) << "</td>"
      << (have_ma ? "<td class=\"l w\">" + (mx.str().empty() ? "–" : mx.str()) + "</td>" : "") << "</tr>\n";
  }
  o << "</tbody></table></div>\n";
}

void comparisonTable(std::ostringstream& o, const json& j) {
  std::ostringstream rows;
  for (const auto& m : j["muscles"]) {
    if (!m.contains("gradient_comparison") || !m["gradient_comparison"].is_array()) continue;
    for (const auto& c : m["gradient_comparison"])
      rows << "<tr><td class=\"l\">" << escapeXml(jsonString(m, "muscle")) << "</td><td>" << count(m, "dim")
           << "</td><td class=\"l\">" << escapeXml(jsonString(c, "algorithm")) << "</td><td class=\"l\">"
           << escapeXml(jsonString(c, "gradient")) << "</td><td>" << count(c, "starts") << "</td><td>"
           << g3(1e3 * num(c, "time_per_iteration_s")) << "</td><td>" << fmt("%.1f", num(c, "fevals_per_iteration"))
           << "</td><td>" << g3(num(c, "mean_final_cost_mm2")) << "</td></tr>\n";
  }
  if (rows.str().empty()) return;
  o << "<h2 id=\"gradients\">Analytic vs numeric Jacobian (Chen2025 Figs. 2–4)</h2>\n<p class=\"note\">"
       "--compare-gradients: the same random initial points for every variant; cost histories in the muscle "
       "sections (LM blue, dogleg orange, numeric Jacobian dashed).</p>\n<div class=\"tablebox\"><table id=\"comparison\"><thead><tr>"
       "<th>muscle</th><th>dim(p)</th><th>algorithm</th><th>Jacobian</th><th>starts</th>"
       "<th>time / iteration [ms]</th><th>function evaluations / iteration</th><th>mean final J [mm²]</th>"
       "</tr></thead><tbody>\n"
    << rows.str() << "</tbody></table></div>\n";
}

}  // namespace

std::string jsonString(const json& j, const char* key) {
  if (!j.is_object()) return "";
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

std::vector<ArmError> armErrors(const json& j, const MomentArmTable& ma) {
  std::vector<ArmError> out;
  const json empty = json::object();
  const json& ev = j.contains("engine_validation_mean_abs_mm") ? j["engine_validation_mean_abs_mm"] : empty;
  for (const auto& m : j["muscles"]) {
    if (!m.contains("coordinates") || !m["coordinates"].is_array()) continue;
    const json& vm = m.contains("validation_mean_abs_mm") ? m["validation_mean_abs_mm"] : empty;
    for (const auto& c : m["coordinates"]) {
      if (!c.is_string()) continue;
      ArmError a{jsonString(m, "muscle"), c.get<std::string>(), kNaN, kNaN, kNaN, kNaN, 0};
      a.model_mean = num(vm, a.coordinate.c_str());
      a.engine_mean = num(ev, (a.muscle + "/" + a.coordinate).c_str());
      double mm = -1, em = -1;
      for (const auto& r : ma.rows) {
        if (r.muscle != a.muscle || r.coordinate != a.coordinate || r.set != "validation") continue;
        ++a.configurations;
        if (std::isfinite(r.model_mm)) mm = std::max(mm, std::abs(r.model_mm - r.target_mm));
        if (std::isfinite(r.engine_mm)) em = std::max(em, std::abs(r.engine_mm - r.target_mm));
      }
      a.model_max = mm >= 0 ? mm : kNaN;
      a.engine_max = em >= 0 ? em : kNaN;
      if (std::isfinite(a.model_mean) || std::isfinite(a.engine_mean) || a.configurations) out.push_back(a);
    }
  }
  return out;
}

std::string muscleNote(const json& m) {
  std::ostringstream o;
  o << "<p class=\"note\">dim(p) " << count(m, "dim") << ", " << count(m, "configurations")
    << " calibration configurations, " << count(m, "starts_run") << " starts (stage " << count(m, "stage")
    << "), best J/(N m) = " << g3(num(m, "normalized_cost_mm2")) << " mm², " << fmt("%.2f", num(m, "wall_s"))
    << " s wall";
  if (std::isfinite(num(m, "reference_cost_mm2")))
    o << "; J of the model's own parameters " << g3(num(m, "reference_cost_mm2")) << " mm²";
  o << ".";
  if (m.contains("notes") && m["notes"].is_array()) {
    std::string sep = " Notes: ";
    for (const auto& n : m["notes"])
      if (n.is_string()) o << sep << escapeXml(n.get<std::string>()), sep = "; ";
  }
  o << "</p>\n";
  return o.str();
}

std::string renderPage(const json& j, const std::vector<ArmError>& arms, bool have_ma, bool have_history_csv,
                       const std::string& validation, const std::string& muscles) {
  std::ostringstream o;
  const std::string model = jsonString(j, "model");
  o << detail::pageHead("sinew calibrate report", kStyle) << "<h1>sinew calibrate: "
    << escapeXml(model.empty() ? "(model not recorded)" : model)
    << "</h1>\n<p class=\"stats\">" << j["muscles"].size() << " muscle(s); method " << escapeXml(methodText(j))
    << ", structure " << escapeXml(jsonString(j, "structure")) << ", " << noiseText(j) << "; "
    << escapeXml(jsonString(j, "algorithm")) << " (" << escapeXml(jsonString(j, "gradient")) << " Jacobian), "
    << count(j, "jobs") << " thread(s), seed " << count(j, "seed") << ", early exit k = "
    << g3(num(j, "threshold_mm2")) << " mm²</p>\n<p class=\"note\">Muscle-path calibration from moment arms "
    << "(Chen et al., IEEE TBME 2025). Sections: <a href=\"#summary\">summary</a> · <a href=\"#muscles\">per "
       "muscle</a> · <a href=\"#validation\">validation errors</a> · muscles:";
  for (const auto& m : j["muscles"])
    o << " <a href=\"#m-" << escapeXml(jsonString(m, "muscle")) << "\">" << escapeXml(jsonString(m, "muscle"))
      << "</a>";
  o << ". Calibrated model: <code>" << escapeXml(jsonString(j, "calibrated_osim"))
    << "</code>." << (hasComparison(j) ? " <a href=\"#gradients\">Analytic vs numeric Jacobian</a>." : "")
    << " Regenerate with <code>sinew report DIR</code>."
    << (have_history_csv ? "" : " (No cost_history.csv: cost histories of the best runs from calibration.json.)")
    << "</p>\n";
  flagBox(o, arms, have_ma);
  table1(o, j);
  muscleTable(o, j, arms, have_ma);
  o << validation << muscles;
  comparisonTable(o, j);
  o << detail::pageTail(kCheckCounts);
  return o.str();
}

}  // namespace sinew::report::calib_detail
