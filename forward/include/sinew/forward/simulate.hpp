// Forward simulation of force-driven wrapping scenes: point masses,
// fixed and prescribed bodies, NGV surfaces attached to bodies, and elastic
// cables wrapping over ordered obstacles. The cable is a massless string with
//   T = max(0, k (L - L0) + c Ldot)
// where L is the NGV path length (Scholz2015 Eq. 74) and Ldot its lengthening
// speed (Scholz2015 Eq. 81). T is applied as a Simbody Force::Custom along the
// path's straight segments (engine/muscle_path.hpp: applyMuscleTension), i.e. on
// the cable end bodies and, at every contact point P_i / Q_i, on the obstacle
// bodies. Its elastic energy (1/2) k max(0, L - L0)^2 is the element's potential
// energy, so MultibodySystem::calcEnergy() is the conserved total for c = 0.
//
// Warm start and trial steps: an explicit integrator evaluates forces at trial
// states (RK stages, rejected steps) that are never accepted. Each cable keeps
// the NGV warm start of the LAST ACCEPTED state; every force evaluation solves
// from a copy of it (the result is cached keyed on q, so repeated realizations
// of one state solve once). After every accepted step the driver calls
// SceneSystem::acceptStep(state), which solves at that state and stores its
// path as the new accepted warm start. A rejected step therefore never
// influences a later solve.
//
// Reference: A. Scholz, M. Sherman, I. Stavness, S. Delp, A. Kecskemethy, "A fast
// multi-obstacle muscle wrapping method using natural geodesic variations",
// Multibody System Dynamics 36 (2016) 195-219, doi:10.1007/s11044-015-9451-0.
//
// Scene JSON schema: docs/simulate.md.
#pragma once

#include <sinew/engine/muscle_path.hpp>
#include <sinew/forward/errors.hpp>
#include <sinew/wrapping/path.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Simbody.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace sinew::forward {

enum class SimBodyKind { Fixed, PointMass, Prescribed };

struct SimBodySpec {
  std::string name;
  SimBodyKind kind = SimBodyKind::Fixed;
  double mass = 1;                                    ///< [kg]
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m] in G (initial for a point mass)
  Eigen::Matrix3d R_GB = Eigen::Matrix3d::Identity();  ///< body orientation (fixed/prescribed)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< [m/s] initial (point mass)
  // Prescribed: p(t) = position + direction * amplitude * sin(2 pi frequency t + phase).
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();
  double amplitude = 0, frequency = 0, phase = 0;     ///< [m], [Hz], [rad]
};

struct SimSurfaceSpec {
  std::string name, body, shape;
  std::shared_ptr<const wrapping::Surface> surface;
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  ///< surface frame in the body frame
  nlohmann::json params;  ///< the scene's JSON object (for output / viewers)
};

struct SimCableObstacle {
  std::string surface;                    ///< SimSurfaceSpec::name
  std::optional<Eigen::Vector3d> hint_S;  ///< contact hint in the surface frame
  /// Optional initial geodesic (in S) for the first solve (e.g. several turns).
  std::optional<wrapping::GeodesicParams> initial;
};

struct SimCableSpec {
  std::string name;
  std::string origin_body, insertion_body;
  Eigen::Vector3d origin_B = Eigen::Vector3d::Zero(), insertion_B = Eigen::Vector3d::Zero();
  std::vector<SimCableObstacle> obstacles;  ///< ordered origin -> insertion
  double stiffness = 0;                     ///< k [N/m]
  double rest_length = 0;                   ///< L0 [m]
  double damping = 0;                       ///< c [N s/m]
};

struct SimIntegratorSpec {
  std::string type = "rkm";  ///< rkm (Runge-Kutta-Merson), rkf (Feldberg), rk3, verlet
  double accuracy = 1e-6;
  double max_step = 0;       ///< [s], 0: no limit
  double min_step = 0;
};

struct SimSceneSpec {
  std::string source;  ///< file name for messages
  Eigen::Vector3d gravity = Eigen::Vector3d(0, -9.80665, 0);
  std::vector<SimBodySpec> bodies;  ///< ground is the implicit body "ground"
  std::vector<SimSurfaceSpec> surfaces;
  std::vector<SimCableSpec> cables;
  SimIntegratorSpec integrator;
  wrapping::SolverOptions solver;
  double start_time = 0, end_time = 1, output_interval = 0.01;
};

/// Builds a surface from one surface object (e.g. the `sinew wrap` shape registry).
using SimShapeFactory =
    std::function<std::shared_ptr<const wrapping::Surface>(const nlohmann::json& surface, const std::string& where)>;

/// Parse a scene. Throws SceneError naming `source` and the field.
SimSceneSpec parseSimScene(const nlohmann::json& scene, const std::string& source, const SimShapeFactory& shapes);
/// Read a scene file. Relative "points_file" entries are resolved against the
/// scene file's directory first. Throws SceneError.
SimSceneSpec readSimSceneFile(const std::string& path, const SimShapeFactory& shapes);

/// Cable quantities at one state.
struct CableReading {
  double length = 0, length_dot = 0, tension = 0, elastic_energy = 0;
  bool converged = true;
  std::vector<bool> in_contact;
};

/// Counters of the wrapping work inside force evaluations.
struct WrapCounters {
  long solves = 0, newton_iterations = 0, failures = 0;  ///< every force evaluation (trial states included)
  /// Accepted integrator states (one per cable and accepted step): how many paths
  /// were solved, how many of them did not converge, and the contact changes
  /// between consecutive accepted states (summed over obstacles).
  long accepted = 0, accepted_unconverged = 0, lift_offs = 0, touch_downs = 0;
  double seconds = 0;  ///< wall time in solvePath
  std::string last_error;  ///< latest exception from a path solve (e.g. an end inside an obstacle)
};

/// The Simbody system of a scene. Not copyable (Simbody keeps references).
class SceneSystem {
 public:
  explicit SceneSystem(const SimSceneSpec& spec);
  ~SceneSystem();
  SceneSystem(const SceneSystem&) = delete;
  SceneSystem& operator=(const SceneSystem&) = delete;

  const SimSceneSpec& spec() const { return spec_; }
  const SimTK::MultibodySystem& system() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }

  /// Initial state (positions, velocities, prescribed motion at start_time),
  /// realized to Velocity, with every cable's first path solved and accepted.
  SimTK::State initialState();
  /// Commit the paths at an accepted state as the warm starts of later solves.
  void acceptStep(const SimTK::State& s);

  int numCables() const { return static_cast<int>(cables_.size()); }
  /// Cable quantities at s (realized to Velocity).
  CableReading readCable(int cable, const SimTK::State& s) const;
  /// Solved path at s: straight segments (pairs of points) and sampled geodesics, in G.
  nlohmann::json cableGeometry(int cable, const SimTK::State& s) const;
  /// Total energy: kinetic + gravity + cable elastic [J] (s realized to Velocity).
  double totalEnergy(const SimTK::State& s) const;

  /// State column labels (OpenSim 4 style) and values, see docs/simulate.md.
  std::vector<std::string> stateLabels() const;
  std::vector<double> stateValues(const SimTK::State& s) const;
  /// Ground pose of a scene body (position, rotation row-major) at s.
  nlohmann::json bodyPoses(const SimTK::State& s) const;

  const WrapCounters& wrapCounters() const { return counters_; }

  struct Cable;  // defined in simulate_scene_system.cpp

 private:
  SimSceneSpec spec_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<SimTK::MobilizedBodyIndex> body_mobod_;  // per spec body
  std::vector<std::unique_ptr<Cable>> cables_;
  mutable WrapCounters counters_;
};

/// Cooperative stop of a running simulation (e.g. from a SIGINT/SIGTERM handler:
/// async-signal-safe, a lock-free atomic store). runScene and simulateMuscleDriven
/// check it after every accepted step and return early with `interrupted` set;
/// the outputs then hold the frames up to the stop.
void requestSimulationStop(int signal_number);
/// The signal number given to requestSimulationStop (0: none pending).
int simulationStopRequest();
void clearSimulationStop();

/// Integration statistics of one run.
struct SimRunStats {
  int steps_taken = 0, steps_attempted = 0, error_test_failures = 0, realizations = 0;
  int output_frames = 0;
  bool interrupted = false;  ///< stopped early by requestSimulationStop
  double sim_time = 0, wall_seconds = 0;
  double realTimeFactor() const { return wall_seconds > 0 ? sim_time / wall_seconds : 0; }
  WrapCounters wrap;
};

/// Called at every output time with the (accepted, non-interpolated) state.
using SimFrameCallback = std::function<void(const SimTK::State&)>;

/// Integrates from `initial` to spec.end_time with the scene's integrator,
/// stopping exactly at every output time (no interpolation), committing warm
/// starts after every accepted step. Throws SceneError if the integrator fails.
SimRunStats runScene(SceneSystem& sys, const SimTK::State& initial, const SimFrameCallback& frame);

/// Runs the scene and writes into out_dir (created if needed), each file
/// atomically (temp file, then rename):
///   states.sto  q and u of every moving body (OpenSim 4 column names)
///   cables.sto  per cable length, lengthening_speed, tension; energy columns
///   paths.json  surfaces + per output frame body poses and path geometry
///   summary.json run statistics (steps, rejected steps, real-time factor, wrapping share)
SimRunStats runSceneToFiles(SceneSystem& sys, const std::string& out_dir);


}  // namespace sinew::forward
