// Output files of a scene run (see simulate.hpp: runSceneToFiles).
#include <sinew/forward/simulate.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/result_set.hpp>
#include <sinew/models/storage.hpp>
#include <sinew/wrapping/surfaces_shapes.hpp>

#include <filesystem>
#include <fstream>
#include <unistd.h>

namespace sinew::forward {

using namespace engine;  // forward/ builds on the engine's muscle paths and errors

namespace {

// Wireframe polylines (in S) of surfaces a viewer cannot draw from their
// parameters alone: a polynomial patch is sampled on an 9 x 9 grid of lines.
nlohmann::json surfaceWire(const wrapping::Surface& surface) {
  nlohmann::json wire = nlohmann::json::array();
  const auto* patch = dynamic_cast<const wrapping::PolynomialPatchSurface*>(&surface);
  if (!patch) return wire;
  const wrapping::PatchDomain& d = patch->domain();
  constexpr int kLines = 9, kSamples = 24;
  auto point = [&](double x, double y) {
    double h[6];
    patch->height(x, y, h);  // h[0] = z(x, y)
    return nlohmann::json::array({x, y, h[0]});
  };
  for (int dir = 0; dir < 2; ++dir)
    for (int i = 0; i < kLines; ++i) {
      nlohmann::json line = nlohmann::json::array();
      const double a = double(i) / (kLines - 1);
      for (int k = 0; k <= kSamples; ++k) {
        const double b = double(k) / kSamples;
        const double x = d.x_min + (dir == 0 ? a : b) * (d.x_max - d.x_min);
        const double y = d.y_min + (dir == 0 ? b : a) * (d.y_max - d.y_min);
        line.push_back(point(x, y));
      }
      wire.push_back(line);
    }
  return wire;
}

}  // namespace

SimRunStats runSceneToFiles(SceneSystem& sys, const std::string& out_dir) {
  // The four files land together or not at all (issue 24); staged before the
  // run, so an unwritable folder fails before the simulation, not after it.
  models::StagedFiles set(out_dir);

  models::Storage states;
  states.name = "states";
  states.labels = sys.stateLabels();
  states.in_degrees = false;
  models::Storage cables;
  cables.name = "cables";
  cables.in_degrees = false;
  for (const auto& c : sys.spec().cables)
    for (const char* q : {"/length", "/lengthening_speed", "/tension"}) cables.labels.push_back("/forceset/" + c.name + q);
  for (const char* e : {"kinetic_energy", "potential_energy", "total_energy"}) cables.labels.push_back(e);

  nlohmann::json frames = nlohmann::json::array();
  const SimTK::MultibodySystem& system = sys.system();
  SimRunStats st = runScene(sys, sys.initialState(), [&](const SimTK::State& s) {
    states.time.push_back(s.getTime());
    states.data.push_back(sys.stateValues(s));
    std::vector<double> row;
    nlohmann::json paths = nlohmann::json::array();
    for (int i = 0; i < sys.numCables(); ++i) {
      const CableReading r = sys.readCable(i, s);
      row.insert(row.end(), {r.length, r.length_dot, r.tension});
      paths.push_back(sys.cableGeometry(i, s));
    }
    system.realize(s, SimTK::Stage::Dynamics);
    const double ke = system.calcKineticEnergy(s), pe = system.calcPotentialEnergy(s);
    row.insert(row.end(), {ke, pe, ke + pe});
    cables.time.push_back(s.getTime());
    cables.data.push_back(row);
    frames.push_back({{"time", s.getTime()}, {"bodies", sys.bodyPoses(s)}, {"cables", paths}});
  });

  nlohmann::json surfaces = nlohmann::json::array();
  for (const auto& s : sys.spec().surfaces) {
    nlohmann::json X = nlohmann::json::array();
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 4; ++k) X.push_back(s.X_BS.matrix()(r, k));
    nlohmann::json entry = {{"name", s.name}, {"body", s.body}, {"shape", s.shape}, {"X_BS", X}, {"params", s.params}};
    const nlohmann::json wire = surfaceWire(*s.surface);
    if (!wire.empty()) entry["wire"] = wire;
    surfaces.push_back(entry);
  }
  nlohmann::json bodies = nlohmann::json::array();
  for (const auto& b : sys.spec().bodies) {
    const char* kind = b.kind == SimBodyKind::Fixed ? "fixed" : b.kind == SimBodyKind::PointMass ? "point_mass"
                                                                                                 : "prescribed";
    bodies.push_back({{"name", b.name}, {"type", kind}, {"mass", b.mass}});
  }
  const nlohmann::json paths = {{"format", "sinew-simulate-paths-1"},
                                {"scene", sys.spec().source},
                                {"gravity", {sys.spec().gravity[0], sys.spec().gravity[1], sys.spec().gravity[2]}},
                                {"bodies", bodies},
                                {"surfaces", surfaces},
                                {"frames", frames}};
  const nlohmann::json summary = {
      {"scene", sys.spec().source},
      {"integrator", sys.spec().integrator.type},
      {"accuracy", sys.spec().integrator.accuracy},
      {"sim_time", st.sim_time},
      {"interrupted", st.interrupted},
      {"wall_seconds", st.wall_seconds},
      {"real_time_factor", st.realTimeFactor()},
      {"steps_taken", st.steps_taken},
      {"steps_attempted", st.steps_attempted},
      {"error_test_failures", st.error_test_failures},
      {"realizations", st.realizations},
      {"output_frames", st.output_frames},
      {"wrap_solves", st.wrap.solves},
      {"wrap_newton_iterations", st.wrap.newton_iterations},
      {"wrap_converged_solves", st.wrap.solves - st.wrap.failures},
      {"wrap_unconverged_solves", st.wrap.failures},
      {"accepted_paths", st.wrap.accepted},
      {"accepted_unconverged_paths", st.wrap.accepted_unconverged},
      {"lift_offs", st.wrap.lift_offs},
      {"touch_downs", st.wrap.touch_downs},
      {"wrap_seconds", st.wrap.seconds},
      {"wrap_share", st.wall_seconds > 0 ? st.wrap.seconds / st.wall_seconds : 0.0}};
  models::writeStorage(states, set.path("states.sto"));
  models::writeStorage(cables, set.path("cables.sto"));
  set.addText("paths.json", paths.dump());
  set.addText("summary.json", summary.dump(2) + "\n");
  set.commit();
  return st;
}

}  // namespace sinew::forward
