// Scene shapes for `sinew wrap` backed by the numeric surfaces:
//   {"shape": "ellipsoid", "radii": [a, b, c]}
//   {"shape": "torus", "major_radius": R, "minor_radius": r}
//   {"shape": "elliptic_torus", "major_radius": R, "tube_radii": [a, b]}
//   {"shape": "patch", "domain": [x_min, x_max, y_min, y_max], "degree": n,
//    "coefficients": [...]            (ordering: PolynomialPatchSurface)
//    | "points": [[x, y, z], ...]      (least-squares fit)
//    | "points_file": "file.csv"}      (x,y,z rows; '#' comments; path as given)
//   {"shape": "implicit_ellipsoid", "radii": [a, b, c]}
//   {"shape": "superellipsoid", "radii": [a, b, c], "exponent": p}
// Optional on every numeric shape: "tolerance" (integrator rel. tolerance, default 1e-10).
// Position/orientation/hint/velocities are handled by the core parser (wrap_scene.cpp).
#include "wrap_shapes_numeric.hpp"

#include <sinew/forward/wrap_scene.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/json_read.hpp>

#include <sinew/wrapping/surfaces_shapes.hpp>

#include <fstream>
#include <sstream>

namespace sinew::forward {
namespace {

using wrapping::NumericShootOptions;
using SurfacePtr = std::shared_ptr<const wrapping::Surface>;

NumericShootOptions shootOptions(const nlohmann::json& o, const std::string& where) {
  NumericShootOptions opt;
  if (o.contains("tolerance")) {
    opt.rel_tol = scenePositive(o, "tolerance", where);
    opt.abs_tol = 1e-2 * opt.rel_tol;
  }
  std::string why;
  if (!opt.isValid(&why)) throw SceneError(where + ".tolerance: " + why);
  return opt;
}

Eigen::Vector2d vector2(const nlohmann::json& o, const std::string& key, const std::string& where) {
  if (!o.contains(key)) throw SceneError(where + ": missing field '" + key + "'");
  const auto& v = o.at(key);
  if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
    throw SceneError(where + "." + key + ": expected an array of 2 numbers, got " + models::describeJson(v));
  return {v[0].get<double>(), v[1].get<double>()};
}

SurfacePtr makeEllipsoid(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::EllipsoidSurface>(sceneVector3(o, "radii", where), shootOptions(o, where));
}

SurfacePtr makeTorus(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::TorusSurface>(scenePositive(o, "major_radius", where),
                                                  scenePositive(o, "minor_radius", where), shootOptions(o, where));
}

SurfacePtr makeEllipticTorus(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::EllipticTorusSurface>(
      scenePositive(o, "major_radius", where), vector2(o, "tube_radii", where), shootOptions(o, where));
}

SurfacePtr makeImplicitEllipsoid(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::SuperellipsoidSurface>(sceneVector3(o, "radii", where), 2.0,
                                                           shootOptions(o, where));
}

SurfacePtr makeSuperellipsoid(const nlohmann::json& o, const std::string& where) {
  return std::make_shared<wrapping::SuperellipsoidSurface>(
      sceneVector3(o, "radii", where), sceneNumber(o, "exponent", where), shootOptions(o, where));
}

Eigen::MatrixX3d readPointsCsv(const std::string& path, const std::string& where) {
  std::istringstream in;
  try {
    in.str(models::readTextFile(path));  // regular files only (a FIFO would block)
  } catch (const models::ParseError& e) {
    throw SceneError(where + ".points_file: " + e.what());
  }
  std::vector<Eigen::Vector3d> pts;
  std::string line;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty() || line[0] == '#' || line.find_first_not_of(" \t\r") == std::string::npos) continue;
    std::string fields = line;
    for (char& c : fields)
      if (c == ',') c = ' ';
    std::istringstream ss(fields);
    Eigen::Vector3d p;
    if (!(ss >> p[0] >> p[1] >> p[2])) {
      const bool header = line.find_first_of("xyzXYZ") != std::string::npos;
      if (pts.empty() && header) continue;  // header row such as "x,y,z"
      throw SceneError(path + ":" + std::to_string(lineno) + ": expected 'x,y,z', got '" + line + "'");
    }
    pts.push_back(p);
  }
  Eigen::MatrixX3d m(static_cast<Eigen::Index>(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) m.row(Eigen::Index(i)) = pts[i].transpose();
  return m;
}

SurfacePtr makePatch(const nlohmann::json& o, const std::string& where) {
  if (!o.contains("domain") || !o.at("domain").is_array() || o.at("domain").size() != 4)
    throw SceneError(where + ".domain: expected [x_min, x_max, y_min, y_max]");
  const auto& d = o.at("domain");
  for (std::size_t i = 0; i < 4; ++i)
    if (!d[i].is_number()) throw SceneError(where + ".domain[" + std::to_string(i) + "]: expected a number");
  const wrapping::PatchDomain dom{d[0].get<double>(), d[1].get<double>(), d[2].get<double>(), d[3].get<double>()};
  const int degree = o.contains("degree") ? int(sceneNumber(o, "degree", where)) : 4;
  const NumericShootOptions opt = shootOptions(o, where);
  if (o.contains("coefficients")) {
    const auto& c = o.at("coefficients");
    if (!c.is_array()) throw SceneError(where + ".coefficients: expected an array of numbers");
    Eigen::VectorXd coeff(static_cast<Eigen::Index>(c.size()));
    for (std::size_t i = 0; i < c.size(); ++i) {
      if (!c[i].is_number()) throw SceneError(where + ".coefficients[" + std::to_string(i) + "]: expected a number");
      coeff[Eigen::Index(i)] = c[i].get<double>();
    }
    return std::make_shared<wrapping::PolynomialPatchSurface>(dom, degree, coeff, opt);
  }
  Eigen::MatrixX3d pts;
  if (o.contains("points")) {
    const auto& p = o.at("points");
    if (!p.is_array()) throw SceneError(where + ".points: expected an array of [x, y, z]");
    pts.resize(static_cast<Eigen::Index>(p.size()), 3);
    for (std::size_t i = 0; i < p.size(); ++i) {
      nlohmann::json holder = {{"p", p[i]}};
      pts.row(Eigen::Index(i)) = sceneVector3(holder, "p", where + ".points[" + std::to_string(i) + "]").transpose();
    }
  } else if (o.contains("points_file")) {
    if (!o.at("points_file").is_string()) throw SceneError(where + ".points_file: expected a string");
    pts = readPointsCsv(o.at("points_file").get<std::string>(), where);
  } else {
    throw SceneError(where + ": a patch needs 'coefficients', 'points' or 'points_file'");
  }
  return std::make_shared<wrapping::PolynomialPatchSurface>(
      wrapping::PolynomialPatchSurface::fit(dom, degree, pts, nullptr, opt));
}

}  // namespace

namespace detail {
void addNumericWrapShapes(std::map<std::string, WrapShapeFactory>& shapes) {
  shapes["ellipsoid"] = &makeEllipsoid;
  shapes["torus"] = &makeTorus;
  shapes["elliptic_torus"] = &makeEllipticTorus;
  shapes["patch"] = &makePatch;
  shapes["implicit_ellipsoid"] = &makeImplicitEllipsoid;
  shapes["superellipsoid"] = &makeSuperellipsoid;
}
}  // namespace detail

}  // namespace sinew::forward
