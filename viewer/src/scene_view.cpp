// A `sinew simulate SCENE` run (paths.json, format sinew-simulate-paths-1) as
// view data: point masses as spheres, cables as their straight segments and
// geodesics (as the scene run wrote them), coloured by tension.
#include <sinew/viewer/view.hpp>

#include "view_internal.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sinew::viewer {

namespace {

Point point(const nlohmann::json& j, const std::string& where) {
  if (!j.is_array() || j.size() != 3) throw ViewerError(where + ": expected a point [x, y, z]");
  return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()};
}

std::vector<Point> polyline(const nlohmann::json& j, const std::string& where) {
  std::vector<Point> out;
  if (!j.is_array()) throw ViewerError(where + ": expected an array of points");
  for (const auto& p : j) out.push_back(point(p, where));
  return out;
}

}  // namespace

ViewData sceneViewData(const ResultFolder& f) {
  const nlohmann::json& j = f.summary;
  const std::string src = (std::filesystem::path(f.dir) / "paths.json").string();
  ViewData d;
  d.kind = ResultKind::SimulateScene;
  d.title = "scene " + j.value("scene", std::string("?")) + " - " + std::filesystem::path(f.dir).filename().string();
  try {
    if (j.contains("gravity")) d.gravity = point(j["gravity"], src + ": gravity");
    // Bodies with a pose in the frames; point masses drawn as spheres.
    for (const auto& b : j.value("bodies", nlohmann::json::array())) {
      ViewBody vb;
      vb.name = b.at("name").get<std::string>();
      if (b.value("type", "") == "point_mass") vb.solids.push_back(Solid{"sphere", {0, 0, 0}, {0, 0, 0}, 0});
      d.bodies.push_back(vb);
    }
    for (const auto& s : j.value("surfaces", nlohmann::json::array())) {
      ViewSurface vs;
      vs.name = s.value("name", "");
      vs.body = s.value("body", "ground");
      vs.shape = s.value("shape", "");
      const auto& X = s.at("X_BS");  // 3x4 row-major [R | p]
      if (!X.is_array() || X.size() != 12) throw ViewerError(src + ": surface " + vs.name + ": X_BS: expected 12 numbers");
      for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) vs.X_BS[size_t(3 * r + k)] = X[size_t(4 * r + k)].get<double>();
        vs.X_BS[size_t(9 + r)] = X[size_t(4 * r + 3)].get<double>();
      }
      vs.params = s.value("params", nlohmann::json::object());
      if (s.contains("wire")) vs.params["wire"] = s["wire"];
      d.surfaces.push_back(vs);
    }
    const auto& frames = j.at("frames");
    double tmax = 0, lo = 1e300, hi = -1e300;
    for (size_t k = 0; k < frames.size(); ++k) {
      const auto& fj = frames[k];
      const std::string where = src + ": frames[" + std::to_string(k) + "]";
      ViewFrame fr;
      fr.time = fj.at("time").get<double>();
      for (const ViewBody& b : d.bodies) {
        Pose X{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
        if (fj.contains("bodies") && fj["bodies"].contains(b.name)) {
          const auto& bj = fj["bodies"][b.name];
          const Point p = point(bj.at("position"), where + ": " + b.name);
          if (bj.contains("rotation") && bj["rotation"].size() == 9)
            for (size_t r = 0; r < 9; ++r) X[r] = bj["rotation"][r].get<double>();
          X[9] = p[0], X[10] = p[1], X[11] = p[2];
        }
        fr.bodies.push_back(X);
      }
      for (const auto& c : fj.at("cables")) {
        if (k == 0) d.muscles.push_back(c.value("name", "cable"));
        MuscleFrame m;
        for (const auto& seg : c.at("segments")) {
          m.lines.push_back(polyline(seg, where));
          const auto& l = m.lines.back();
          for (size_t i = 0; i + 1 < l.size(); ++i)
            m.straight_length += std::hypot(l[i + 1][0] - l[i][0], l[i + 1][1] - l[i][1], l[i + 1][2] - l[i][2]);
          for (const Point& p : l) lo = std::min({lo, p[0], p[1], p[2]}), hi = std::max({hi, p[0], p[1], p[2]});
        }
        for (const auto& g : c.value("geodesics", nlohmann::json::array())) m.geodesics.push_back(polyline(g.at("points"), where));
        m.value = c.value("tension", 0.0);
        m.force = m.value;
        m.geodesic_length = std::max(0.0, c.value("length", 0.0) - m.straight_length);
        tmax = std::max(tmax, std::abs(m.value));
        fr.muscles.push_back(std::move(m));
      }
      if (fr.muscles.size() != d.muscles.size()) throw ViewerError(where + ": expected " + std::to_string(d.muscles.size()) + " cables");
      d.frames.push_back(std::move(fr));
    }
    const double extent = hi > lo ? hi - lo : 1.0;
    for (ViewBody& b : d.bodies)
      for (Solid& s : b.solids) s.radius = 0.02 * extent;
    d.colour_by = "tension";
    d.colour_max = tmax > 0 ? tmax : 1.0;
    d.force_max = tmax;
  } catch (const nlohmann::json::exception& e) {
    throw ViewerError(src + ": unexpected content: " + e.what());
  }
  return d;
}

}  // namespace sinew::viewer
