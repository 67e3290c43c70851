// The page: view data as JSON, three.js inlined, written atomically.
#include <sinew/models/io.hpp>
#include <sinew/viewer/view.hpp>

#include "view_internal.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#ifndef SINEW_THREE_JS_DIR
#define SINEW_THREE_JS_DIR "/usr/share/javascript/three"
#endif

namespace sinew::viewer {

namespace fs = std::filesystem;

namespace {

// Positions to 0.1 um: far below what a page can show, and short JSON.
constexpr double kRound = 1e7;
double rnd(double v) { return std::round(v * kRound) / kRound; }
nlohmann::json pt(const Point& p) { return {rnd(p[0]), rnd(p[1]), rnd(p[2])}; }
nlohmann::json pose(const Pose& X) {
  nlohmann::json a = nlohmann::json::array();
  for (double v : X) a.push_back(rnd(v));
  return a;
}
nlohmann::json lines(const std::vector<std::vector<Point>>& ls) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& l : ls) {
    nlohmann::json b = nlohmann::json::array();
    for (const Point& p : l) b.push_back(pt(p));
    a.push_back(b);
  }
  return a;
}

// three.js and its orbit controls (Debian libjs-three, r111: classic scripts
// defining the global THREE). SINEW_THREE_JS_DIR in the environment overrides.
std::string threeSource() {
  const char* env = std::getenv("SINEW_THREE_JS_DIR");
  const fs::path dir = env && *env ? fs::path(env) : fs::path(SINEW_THREE_JS_DIR);
  std::string js;
  for (const fs::path& p : {dir / "three.min.js", dir / "examples/js/controls/OrbitControls.js"}) {
    std::ifstream in(p, std::ios::binary);
    if (!in)
      throw ViewerError(p.string() + ": three.js not found (install Debian's libjs-three: scripts/install-deps.sh; "
                        "or set SINEW_THREE_JS_DIR to a folder holding three.min.js and examples/js/controls/)");
    std::ostringstream os;
    os << in.rdbuf();
    js += os.str() + "\n";
  }
  return js;
}

// "</" would end the inline script element.
std::string scriptSafe(std::string s) {
  for (size_t p = 0; (p = s.find("</", p)) != std::string::npos; p += 3) s.replace(p, 2, "<\\/");
  return s;
}

}  // namespace

nlohmann::json toJson(const ViewData& d) {
  nlohmann::json j;
  j["format"] = "sinew-view-1";
  j["kind"] = toString(d.kind);
  j["title"] = d.title;
  j["gravity"] = {d.gravity[0], d.gravity[1], d.gravity[2]};
  j["colour_by"] = d.colour_by;
  j["colour_max"] = d.colour_max;
  j["force_max"] = d.force_max;
  j["muscles"] = d.muscles;
  j["reactions"] = d.reactions;
  j["notes"] = d.notes;
  nlohmann::json bodies = nlohmann::json::array();
  for (const ViewBody& b : d.bodies) {
    nlohmann::json solids = nlohmann::json::array();
    for (const Solid& s : b.solids) solids.push_back({{"type", s.type}, {"a", pt(s.a)}, {"b", pt(s.b)}, {"r", rnd(s.radius)}});
    bodies.push_back({{"name", b.name}, {"solids", solids}});
  }
  j["bodies"] = bodies;
  nlohmann::json surfaces = nlohmann::json::array();
  for (const ViewSurface& s : d.surfaces)
    surfaces.push_back({{"name", s.name}, {"body", s.body}, {"shape", s.shape}, {"X_BS", pose(s.X_BS)}, {"params", s.params}});
  j["surfaces"] = surfaces;
  nlohmann::json frames = nlohmann::json::array();
  for (const ViewFrame& f : d.frames) {
    nlohmann::json fb = nlohmann::json::array(), fm = nlohmann::json::array(), fr = nlohmann::json::array();
    for (const Pose& X : f.bodies) fb.push_back(pose(X));
    for (const MuscleFrame& m : f.muscles)
      fm.push_back({{"p", lines(m.lines)}, {"g", lines(m.geodesics)}, {"v", m.value}, {"f", m.force},
                    {"L", rnd(m.straight_length + m.geodesic_length)}});
    for (const ReactionFrame& r : f.reactions) fr.push_back({pt(r.point), {r.force[0], r.force[1], r.force[2]}});
    frames.push_back({{"t", f.time}, {"b", fb}, {"m", fm}, {"r", fr}});
  }
  j["frames"] = frames;
  return j;
}

std::string renderPage(const ViewData& d) {
  std::string page = kPageTemplate;
  const std::string three = threeSource();
  const std::string data = scriptSafe(toJson(d).dump());
  page.replace(page.find("__DATA__"), 8, data);  // before three.js is in: the first match is the template's
  page.replace(page.find("__THREE__"), 9, three);
  return page;
}

std::string writeViewPage(const std::string& dir, const std::string& out, const ViewOptions& options, ViewData* data) {
  const ResultFolder f = openResultFolder(dir, options);
  ViewData d = extractViewData(f);
  const std::string path = out.empty() ? (fs::path(f.dir) / "view.html").string() : out;
  models::writeTextFileAtomically(path, renderPage(d));
  if (data) *data = std::move(d);
  return path;
}

}  // namespace sinew::viewer
