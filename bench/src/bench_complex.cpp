// `sinew bench wrapping-complex [--json] [--quick]`: the complex-geometry benchmark of
// Scholz2015 Sec. 6.2 (Fig. 8) on the numeric surfaces, plus the cost of a
// numeric shoot and the numeric-vs-analytic slowdown on cylinders.
//
// Scene (ground frame, metres): O -> cylinder (R 0.03, axis y, wrapped three full
// turns) -> torus (R 0.06, r 0.02; moved vertically, z = 0.02 sin(2 pi t
// / 2.5)) -> polynomial patch (degree 4, least-squares fit to data/scenes/
// ribcage_points.csv) -> elliptic torus (R 0.05, tube radii 0.02 radial / 0.008 axial:
// 312 1/m where the path wraps it) -> I. Both tori have their axis along x, so the
// path wraps their tubes transversally at the bottom of the ring. The paper's run is force-driven (a point mass at the
// insertion); ours is kinematic (only the torus moves), 5 s at 0.02 s steps, contact
// changes off (Scholz2015 Sec. 2 assumes all contacts active).
//
// Reference: A. Scholz, M. Sherman, I. Stavness, S. Delp, A. Kecskemethy, "A fast
// multi-obstacle muscle wrapping method using natural geodesic variations",
// Multibody System Dynamics 36 (2016) 195-219, doi:10.1007/s11044-015-9451-0.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <sinew/error.hpp>
#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/path.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <sinew/bench/bench.hpp>
#include <sinew/data_path.hpp>


namespace {

using Eigen::Vector3d;
using nlohmann::json;
namespace w = sinew::wrapping;

// Figures quoted for comparison (Scholz2015 Sec. 6.2).
constexpr double kPaperStartError = 1.53, kPaperFinalError = 8.72e-14;
constexpr int kPaperStartIterations = 7;
constexpr double kPaperRunMax = 3.93e-4, kPaperRunMean = 2.87e-4;
constexpr double kPaperNumericSlowdown = 2.0;
constexpr double kTargetUsPerShoot = 20.0;
constexpr double kRunTolerance = 1e-3;  // Scholz2015 Sec. 6.2

double cpuMicros() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e6 + double(t.tv_nsec) * 1e-3;
}

Eigen::Matrix3d axisAlongY() {  // S z -> G y
  return Eigen::AngleAxisd(-M_PI / 2, Vector3d::UnitX()).toRotationMatrix();
}
// S z -> G x: a ring in the y-z plane, so the path (along x) crosses the tube at the
// ring's bottom transversally (along the tube it would be a stationary, unstable path).
Eigen::Matrix3d axisAlongX() { return Eigen::AngleAxisd(M_PI / 2, Vector3d::UnitY()).toRotationMatrix(); }

Eigen::MatrixX3d readPoints(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw sinew::Error("cannot open " + path + " (run from the repository or set SINEW_DATA_DIR)");
  std::vector<Vector3d> pts;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    for (char& c : line)
      if (c == ',') c = ' ';
    std::istringstream ss(line);
    Vector3d p;
    if (ss >> p[0] >> p[1] >> p[2]) pts.push_back(p);
  }
  Eigen::MatrixX3d m(Eigen::Index(pts.size()), 3);
  for (std::size_t i = 0; i < pts.size(); ++i) m.row(Eigen::Index(i)) = pts[i].transpose();
  return m;
}

struct Scene {
  w::PathProblem pb;
  double patch_rms = 0;
  static constexpr double kCylR = 0.03, kAlpha = 0.19;
  void setTime(double t) {
    pb.obstacles[1].X_GS.translation() = Vector3d(-0.22, 0.15, 0.0 + 0.02 * std::sin(2 * M_PI * t / 2.5));
  }
};

Scene makeScene(bool analytic_cylinder) {
  Scene s;
  w::PathProblem& pb = s.pb;
  pb.origin_G = Vector3d(-0.55, 0.04, -0.10);
  pb.insertion_G = Vector3d(0.40, 0.15, 0.06);
  w::Obstacle cyl, tor, pat, etor;
  if (analytic_cylinder)
    cyl.surface = std::make_shared<w::CylinderSurface>(Scene::kCylR);
  else
    cyl.surface = std::make_shared<w::ParametricCylinderSurface>(Scene::kCylR);
  cyl.X_GS.linear() = axisAlongY();
  cyl.X_GS.translation() = Vector3d(-0.42, 0, -0.03);
  cyl.name = "cylinder";
  tor.surface = std::make_shared<w::TorusSurface>(0.06, 0.02);
  tor.X_GS.linear() = axisAlongX();
  tor.name = "torus";
  const w::PatchDomain dom{-0.12, 0.12, 0.0, 0.30};
  auto patch = std::make_shared<w::PolynomialPatchSurface>(w::PolynomialPatchSurface::fit(
      dom, 4, readPoints(sinew::dataPath("scenes/ribcage_points.csv")), &s.patch_rms));
  pat.surface = patch;
  pat.X_GS.translation() = Vector3d(0, 0, -0.10);
  pat.name = "ribcage_patch";
  etor.surface = std::make_shared<w::EllipticTorusSurface>(0.05, Eigen::Vector2d(0.02, 0.008));
  etor.X_GS.linear() = axisAlongX();
  etor.X_GS.translation() = Vector3d(0.22, 0.15, -0.01);
  etor.name = "elliptic_torus";
  pb.obstacles = {cyl, tor, pat, etor};
  s.setTime(0);
  return s;
}

// A deliberately poor start: contact points guessed from the layout, three turns on
// the cylinder, unit directions along +x.
w::WarmStart poorStart(const Scene& s) {
  w::WarmStart ws;
  ws.valid = true;
  auto geo = [&](int i, const Vector3d& p_G, const Vector3d& t_G, double len) {
    const w::Obstacle& o = s.pb.obstacles[std::size_t(i)];
    const Eigen::Isometry3d X_SG = o.X_GS.inverse();
    w::GeodesicParams g;
    g.p_S = o.surface->projectToSurface(X_SG * p_G);
    const Vector3d N = o.surface->normal(g.p_S), t = X_SG.linear() * t_G;
    g.t_S = (t - t.dot(N) * N).normalized();
    g.length = len;
    return g;
  };
  const double R = Scene::kCylR, a = Scene::kAlpha;
  const Vector3d c = s.pb.obstacles[0].X_GS.translation();
  ws.geodesics.push_back(geo(0, c + R * Vector3d(-1, 0, 1).normalized(),
                             std::cos(a) * Vector3d(1, 0, 1).normalized() + std::sin(a) * Vector3d::UnitY(),
                             R * (6 * M_PI + 2.4) / std::cos(a)));
  const Vector3d tc = s.pb.obstacles[1].X_GS.translation();
  ws.geodesics.push_back(geo(1, tc - Vector3d(0.01, 0, 0.08), Vector3d::UnitX(), 0.02));
  ws.geodesics.push_back(geo(2, Vector3d(-0.02, 0.15, 0.0), Vector3d::UnitX(), 0.05));
  ws.geodesics.push_back(geo(3, Vector3d(0.215, 0.15, -0.08), Vector3d::UnitX(), 0.01));
  ws.in_contact.assign(4, true);
  return ws;
}

double pathError2(const w::PathProblem& pb, const w::WarmStart& ws) {
  const int m = int(pb.obstacles.size());
  std::vector<w::ngv::GeodesicState> st(static_cast<std::size_t>(m));
  for (int k = 0; k < m; ++k) w::ngv::evalGeodesic(pb.obstacles[std::size_t(k)], ws.geodesics[std::size_t(k)], st[std::size_t(k)]);
  Eigen::VectorXd eps(4 * m);
  w::ngv::evalPathError(pb.origin_G, pb.insertion_G, st, m, eps, nullptr);
  return eps.norm();
}

w::SolverOptions allContacts(double tol) {
  w::SolverOptions o;
  o.tolerance = tol;
  o.contact_changes = false;
  o.check_shortest = false;
  return o;
}

json convergence(Scene& s, w::WarmStart& ws) {
  json rows = json::array();
  w::SolverOptions o = allContacts(1e-13);
  o.max_warm_iterations = 1;
  rows.push_back(pathError2(s.pb, ws));
  int it = 0;
  std::string status;
  for (; it < 30; ++it) {
    const w::PathSolution r = w::solvePath(s.pb, ws, o);
    rows.push_back(pathError2(s.pb, ws));
    status = w::toString(r.status);
    if (r.status == w::SolveStatus::Failed || rows.back().get<double>() < 1e-12) {
      ++it;
      break;
    }
  }
  const double turns = ws.geodesics[0].length * std::cos(Scene::kAlpha) / (2 * M_PI * Scene::kCylR);
  return {{"norm", "2-norm of eps (Eq. 16)"}, {"errors", rows}, {"iterations", it}, {"last_status", status},
          {"cylinder_turns", turns}, {"paper_start", kPaperStartError}, {"paper_final", kPaperFinalError},
          {"paper_iterations", kPaperStartIterations}};
}

json run(Scene& s, w::WarmStart& ws, int steps, std::vector<w::WarmStart>* snapshots) {
  double mx = 0, sum = 0, mx_inf = 0, cpu = 0, min_turns = 1e9, max_turns = 0;
  long iters = 0;
  int failures = 0;
  const w::SolverOptions o = allContacts(kRunTolerance);
  for (int k = 0; k <= steps; ++k) {
    s.setTime(0.02 * k);
    const double t0 = cpuMicros();
    const w::PathSolution r = w::solvePath(s.pb, ws, o);
    cpu += cpuMicros() - t0;
    iters += r.iterations;
    if (r.status == w::SolveStatus::Failed) ++failures;
    const double e2 = pathError2(s.pb, ws);
    mx = std::max(mx, e2);
    mx_inf = std::max(mx_inf, r.path_error);
    sum += e2;
    const double turns = ws.geodesics[0].length * std::cos(Scene::kAlpha) / (2 * M_PI * Scene::kCylR);
    min_turns = std::min(min_turns, turns);
    max_turns = std::max(max_turns, turns);
    if (snapshots != nullptr && k % 10 == 0) snapshots->push_back(ws);
  }
  return {{"steps", steps + 1}, {"tolerance", kRunTolerance}, {"max_error", mx}, {"mean_error", sum / (steps + 1)},
          {"max_error_inf", mx_inf}, {"newton_iterations", iters}, {"failures", failures},
          {"cylinder_turns_min", min_turns}, {"cylinder_turns_max", max_turns},
          {"us_per_step_cpu", cpu / (steps + 1)},
          {"paper_max_error", kPaperRunMax}, {"paper_mean_error", kPaperRunMean}};
}

// CPU microseconds per shoot of each obstacle's geodesics from the run's snapshots.
json shootCost(const Scene& s, const std::vector<w::WarmStart>& snaps, int reps) {
  json out = json::object();
  for (std::size_t i = 0; i < s.pb.obstacles.size(); ++i) {
    const auto& surf = *s.pb.obstacles[i].surface;
    w::GeodesicEnds e;
    const double t0 = cpuMicros();
    long n = 0;
    for (int r = 0; r < reps; ++r)
      for (const auto& ws : snaps) {
        surf.shoot(ws.geodesics[i], e);
        ++n;
      }
    out[s.pb.obstacles[i].name] = {{"surface", surf.typeName()}, {"us_per_shoot", (cpuMicros() - t0) / double(n)},
                                   {"geodesic_length", snaps.back().geodesics[i].length}};
  }
  return out;
}

// Cost per Newton iteration of the three-turn cylinder alone, analytic vs numeric.
json cylinderSlowdown(int steps) {
  auto once = [&](bool analytic) {
    Scene s = makeScene(analytic);
    w::WarmStart ws = poorStart(s);
    w::PathProblem pb;
    pb.obstacles = {s.pb.obstacles[0]};
    const double R = Scene::kCylR, a = Scene::kAlpha;
    const Vector3d P(R, 0, 0), tP(0, std::cos(a), std::sin(a));
    const double L0 = 3 * 2 * M_PI * R / std::cos(a);
    w::GeodesicEnds e;
    w::CylinderSurface(R).shoot(w::GeodesicParams{P, tP, L0}, e);
    const Eigen::Isometry3d& X = pb.obstacles[0].X_GS;
    pb.origin_G = X * (P - 0.3 * tP);
    pb.insertion_G = X * (e.Q.x + 0.3 * e.Q.t);
    w::WarmStart w1;
    w1.valid = true;
    w1.geodesics = {w::GeodesicParams{P, tP, L0}};
    w1.in_contact = {true};
    w::SolverOptions o = allContacts(1e-12);
    o.max_warm_iterations = 2;
    long iters = 0;
    double cpu = 0;
    const Vector3d I0 = pb.insertion_G;
    for (int k = 0; k <= steps; ++k) {
      pb.insertion_G = I0 + 0.05 * std::sin(0.1 * k) * Vector3d(1, 0.5, -0.3);
      const double t0 = cpuMicros();
      const w::PathSolution r = w::solvePath(pb, w1, o);
      cpu += cpuMicros() - t0;
      iters += r.iterations;
    }
    return std::make_pair(cpu / double(std::max(1L, iters)), iters);
  };
  const auto an = once(true), nu = once(false);
  return {{"analytic_us_per_iteration", an.first}, {"numeric_us_per_iteration", nu.first},
          {"analytic_iterations", an.second}, {"numeric_iterations", nu.second},
          {"slowdown", nu.first / an.first}, {"paper_slowdown", kPaperNumericSlowdown}};
}

void print(const json& j) {
  std::printf("Scholz2015 Sec. 6.2 complex geometry (cylinder x3 turns, moving torus, ribcage patch, elliptic torus)\n");
  std::printf("patch fit: degree 4 to %s, rms residual %.2e m\n", "data/scenes/ribcage_points.csv",
              j["patch_fit_rms"].get<double>());
  const json& c = j["convergence"];
  std::printf("\nconvergence from a poor start (||eps||_2 per Newton iteration; paper %.3g -> %.3g in %d):\n",
              kPaperStartError, kPaperFinalError, kPaperStartIterations);
  int k = 0;
  for (const auto& e : c["errors"]) std::printf("  it %2d  %.3e\n", k++, e.get<double>());
  std::printf("  cylinder turns at the solution: %.3f\n", c["cylinder_turns"].get<double>());
  const json& r = j["run"];
  std::printf("\nrun: %d steps of 0.02 s, tolerance %.0e on ||eps||_inf: max ||eps||_2 %.3e, mean %.3e "
              "(paper %.3g / %.3g), max ||eps||_inf %.3e; "
              "%ld Newton iterations, %d failures, turns %.3f..%.3f, %.1f us CPU per step\n",
              r["steps"].get<int>(), kRunTolerance, r["max_error"].get<double>(), r["mean_error"].get<double>(),
              kPaperRunMax, kPaperRunMean, r["max_error_inf"].get<double>(), r["newton_iterations"].get<long>(), r["failures"].get<int>(),
              r["cylinder_turns_min"].get<double>(), r["cylinder_turns_max"].get<double>(),
              r["us_per_step_cpu"].get<double>());
  std::printf("\nus (CPU) per numeric shoot = per numeric surface per Newton iteration (target <= %.0f):\n",
              kTargetUsPerShoot);
  for (const auto& kv : j["shoot"].items())
    std::printf("  %-16s %-18s %7.2f us  (geodesic %.4f m)\n", kv.key().c_str(),
                kv.value()["surface"].get<std::string>().c_str(), kv.value()["us_per_shoot"].get<double>(),
                kv.value()["geodesic_length"].get<double>());
  const json& sl = j["cylinder_slowdown"];
  std::printf("\nthree-turn cylinder, us per Newton iteration: analytic %.2f, numeric %.2f -> slowdown %.2fx "
              "(paper ~%.0fx)\n",
              sl["analytic_us_per_iteration"].get<double>(), sl["numeric_us_per_iteration"].get<double>(),
              sl["slowdown"].get<double>(), kPaperNumericSlowdown);
}

int runBench(int argc, char** argv) {
  CLI::App app{"Scholz2015 Sec. 6.2 complex-geometry benchmark on numeric surfaces"};
  bool json_out = false, quick = false;
  app.add_flag("--json", json_out, "print figures as JSON");
  app.add_flag("--quick", quick, "short run (smoke test)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  Scene s = makeScene(false);
  w::WarmStart ws = poorStart(s);
  json j;
  j["patch_fit_rms"] = s.patch_rms;
  j["convergence"] = convergence(s, ws);
  std::vector<w::WarmStart> snaps;
  j["run"] = run(s, ws, quick ? 25 : 250, &snaps);
  j["shoot"] = shootCost(s, snaps, quick ? 5 : 200);
  j["cylinder_slowdown"] = cylinderSlowdown(quick ? 20 : 250);
  j["integrator"] = "Fehlberg 7(8) (ARKODE table, own stepper), rel tol 1e-10, abs tol 1e-12";
  if (json_out)
    std::cout << j.dump(2) << std::endl;
  else
    print(j);
  return 0;
}

}  // namespace

namespace sinew::bench {
BenchSuite complexSuite() {
  return {"wrapping-complex", "NGV on numeric surfaces: Scholz2015 Sec. 6.2 (cylinder x3, torus, ribcage patch, elliptic torus)",
     &runBench};
}
}  // namespace sinew::bench
