// The HTML around the batch report's charts: header, trial colour key, summary
// table with flagged reserves, notes, and the script that writes the
// <pre id="sinew-check"> counts (charts and series per chart kind, counted from
// the rendered SVG) for scripts/check_page.py.
#include <sinew/report/svg_chart.hpp>

#include "batch_report_internal.hpp"
#include "page.hpp"

#include <cstdio>
#include <cstring>
#include <sstream>

namespace sinew::report::detail {

namespace {

using svg::escapeXml;

std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v + 0.0);  // + 0.0: no "-0"
  if (b[0] == '-' && std::strspn(b + 1, "0.") == std::strlen(b + 1)) return b + 1;
  return b;
}

const char* statusName(TrialResult::Status s) {
  return s == TrialResult::Status::Ok ? "ok" : s == TrialResult::Status::Failed ? "failed" : "resumed";
}

const char* kStyle = R"(<style>
body{font-family:sans-serif;margin:18px 26px;color:#222;max-width:1500px}
h1{font-size:22px;margin:0 0 4px} h2{font-size:18px;margin:26px 0 6px;border-bottom:1px solid #ccc}
h3{font-size:14px;margin:14px 0 4px}
.note{color:#555;font-size:13px;max-width:1100px}
.grid{display:flex;flex-wrap:wrap;gap:10px}
svg.chart{border:1px solid #ddd;background:#fff}
table{border-collapse:collapse;font-size:12px}
.tablebox{max-height:430px;max-width:100%;overflow:auto;display:inline-block;border:1px solid #ccc}
th,td{border:1px solid #ccc;padding:2px 6px;text-align:right;white-space:nowrap}
th{background:#f1f1f1;position:sticky;top:0} td.l{text-align:left}
td.flag{background:#ffd6d6;color:#a00;font-weight:bold}
tr.failed td{background:#fff0e0}
.key{display:flex;flex-wrap:wrap;gap:4px 14px;font-size:12px}
span.sw{display:inline-block;width:18px;height:4px;margin-right:4px;vertical-align:middle}
.flags{background:#fff4f4;border:1px solid #e99;padding:6px 10px;font-size:13px;max-width:1100px}
.stats{font-size:14px}
</style>
)";

// Counts what was drawn (not what was meant to be): charts, and series / bands per chart kind.
const char* kCheckCounts = R"(  var charts = document.querySelectorAll('svg.chart');
  charts.forEach(function(s){
    var k = s.getAttribute('data-kind');
    var e = kinds[k] || (kinds[k] = {charts: 0, series: [], bands: []});
    e.charts++;
    e.series.push(s.querySelectorAll('g.series').length);
    e.bands.push(s.querySelectorAll('g.band').length);
  });
  function same(a){ return a.every(function(v){ return v === a[0]; }) ? a[0] : a; }
  out.charts = charts.length;
  out.series = document.querySelectorAll('svg.chart g.series').length;
  Object.keys(kinds).sort().forEach(function(k){
    out[k + '_charts'] = kinds[k].charts;
    out[k + '_series'] = same(kinds[k].series);
    out[k + '_bands'] = same(kinds[k].bands);
  });
  var ids = {};
  document.querySelectorAll('#summary tbody tr[data-trial]').forEach(function(r){ ids[r.getAttribute('data-trial')] = 1; });
  out.trials = Object.keys(ids).length;
  out.failed = document.querySelectorAll('#summary tbody tr.failed').length;
  out.flagged = document.querySelectorAll('#summary td.flag').length;
  out.flagged_bars = document.querySelectorAll('svg.chart rect.flagged').length;
)";

void summaryTable(std::ostringstream& o, const std::vector<ReportTrial>& trials) {
  o << "<h2 id=\"table\">Summary per trial and joint</h2>\n<p class=\"note\">Peak and mean of the resultant "
       "reaction force |F| over the frames; ×W = peak |F| / weight of the joint's child body and all bodies "
       "distal to it; max |reserve| = largest reserve-actuator generalized force on the joint's coordinate, "
       "share = that / peak |ID joint moment|; <b>red: share &gt; 10 %</b> (OpenSim's rule of thumb: the "
       "muscles do not explain the motion well enough). \"resumed\": unchanged trial kept from an earlier run.</p>\n"
       "<div class=\"tablebox\"><table id=\"summary\"><thead><tr><th>trial</th><th>status</th><th>joint</th><th>peak |F| [N]</th>"
       "<th>at [s]</th><th>peak ×W</th><th>mean |F| [N]</th><th>peak |M| [N·m]</th><th>coordinate</th>"
       "<th>peak |ID moment| [N·m]</th><th>max |reserve| [N·m]</th><th>reserve share [%]</th>"
       "<th>SO failures</th><th>frames</th><th>wall [s]</th></tr></thead><tbody>\n";
  for (size_t i = 0; i < trials.size(); ++i) {
    const TrialResult& r = trials[i].result;
    const std::string id = escapeXml(r.trial.id);
    const std::string sw = "<span class=\"sw\" style=\"background:" + svg::paletteColor(i) + "\"></span>";
    if (r.status == TrialResult::Status::Failed || r.joints.empty()) {
      o << "<tr class=\"failed\" data-trial=\"" << id << "\"><td class=\"l\">" << id << "</td><td class=\"l\">"
        << statusName(r.status) << "</td><td class=\"l\" colspan=\"13\">" << escapeXml(r.error) << "</td></tr>\n";
      continue;
    }
    for (const auto& j : r.joints) {
      const bool has_coord = !j.coordinate.empty();
      o << "<tr data-trial=\"" << id << "\"><td class=\"l\">" << sw << id << "</td><td class=\"l\">"
        << statusName(r.status) << "</td><td class=\"l\">" << escapeXml(j.joint)
        << "</td><td>" << fmt("%.1f", j.peak_force) << "</td><td>" << fmt("%.3f", j.peak_force_time) << "</td><td>"
        << fmt("%.2f", j.peak_force_bw) << "</td><td>" << fmt("%.1f", j.mean_force) << "</td><td>"
        << fmt("%.2f", j.peak_moment) << "</td><td class=\"l\">" << escapeXml(has_coord ? j.coordinate : "(weld)")
        << "</td><td>" << (has_coord ? fmt("%.2f", j.peak_joint_moment) : "") << "</td><td>"
        << (has_coord ? fmt("%.3f", j.max_reserve) : "") << "</td><td" << (j.reserve_flag ? " class=\"flag\"" : "")
        << ">" << (has_coord ? fmt("%.1f", 100 * j.reserve_share) : "") << "</td><td>" << r.so_failures
        << "</td><td>" << r.frames << "</td><td>" << fmt("%.2f", r.wall_s) << "</td></tr>\n";
    }
  }
  o << "</tbody></table></div>\n";
}

}  // namespace

std::string renderPage(const std::vector<ReportTrial>& trials, const std::string& charts) {
  int ok = 0, failed = 0, resumed = 0, flagged = 0, so_fail = 0, solver_trials = 0;
  std::ostringstream flags, notes;
  for (const auto& t : trials) {
    const auto s = t.result.status;
    (s == TrialResult::Status::Failed ? failed : s == TrialResult::Status::Skipped ? resumed : ok)++;
    so_fail += t.result.so_failures;
    solver_trials += s != TrialResult::Status::Failed && (t.result.so_failures || t.result.path_failures);
    for (const auto& j : t.result.joints)
      if (j.reserve_flag) {
        ++flagged;
        flags << "<li>" << escapeXml(t.result.trial.id) << ", " << escapeXml(j.joint) << ": max |reserve| "
              << fmt("%.3f", j.max_reserve) << " N·m = " << fmt("%.1f", 100 * j.reserve_share)
              << " % of the peak joint moment</li>";
      }
    for (const auto& n : t.notes) notes << "<li>" << escapeXml(n) << "</li>";
  }
  std::ostringstream o;
  o << pageHead("sinew batch report", kStyle) << "<h1>sinew batch: joint reactions over " << trials.size()
    << " trials</h1>\n"
    << "<p class=\"stats\">" << ok << " ran, " << resumed << " resumed, " << failed << " failed; " << solver_trials
    << " trial(s) with solver failures (" << so_fail << " static-optimization frame failures); " << flagged
    << " trial-joint(s) with reserves &gt; 10 %.</p>\n<p class=\"note\">Pipeline per trial as <code>sinew id</code>: "
       "kinematics (low-pass), NGV muscle paths, inverse dynamics, static optimization (Ipopt), joint reactions. "
       "Sections: <a href=\"#table\">summary table</a> · <a href=\"#peaks\">peak forces</a> · "
       "<a href=\"#reactions\">reactions vs time</a> · <a href=\"#activations\">activations</a> · "
       "<a href=\"#momentarms\">moment arms</a>. Regenerate with <code>sinew report DIR</code>.</p>\n";
  if (flagged) o << "<div class=\"flags\"><b>Reserves above 10 %:</b><ul>" << flags.str() << "</ul></div>\n";
  o << "<h2>Trial key</h2>\n<div class=\"key\">";
  for (size_t i = 0; i < trials.size(); ++i)
    if (trials[i].has_data)
      o << "<span><span class=\"sw\" style=\"background:" << svg::paletteColor(i) << "\"></span>"
        << escapeXml(trials[i].result.trial.id) << "</span>";
  o << "</div>\n";
  summaryTable(o, trials);
  o << charts;
  if (!notes.str().empty()) o << "<h2>Notes</h2><ul class=\"note\">" << notes.str() << "</ul>\n";
  o << pageTail(kCheckCounts);
  return o.str();
}

}  // namespace sinew::report::detail
