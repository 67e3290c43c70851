// Muscle-driven forward dynamics of an .osim model (arm26): Thelen 2003
// muscles with rigid or elastic tendons, first-order activation dynamics, excitations from a
// controls .sto (one column per muscle) or an OpenSim ControlSet .xml
// (ControlLinear, piecewise linear in time).
//
// State y = (q, u, a, l_f, W, W_f): coordinates, speeds, activations, fibre lengths
// (a state for elastic-tendon muscles only), the work W done by the muscles on the
// skeleton, dW/dt = sum_i T_i (-Ldot_i) (tau = R T with R = -dL/dq, so this is
// exactly the muscles' power), and the fibres' work W_f, dW_f/dt = sum -F_T
// d(l_f cos phi)/dt. Bookkeeping: W = dE_mech, W_f = dE_mech + dE_tendon. Integrated with an adaptive
// Dormand-Prince 5(4) scheme (Dormand & Prince 1980, J. Comp. Appl. Math. 6:19-26)
// around Engine::calcForwardAccelerations (the same Force::Custom muscle element
// and NGV paths as inverse dynamics).
//
// Tendons: MuscleForwardOptions::tendon (as the .osim says by default; arm26 omits
// ignore_tendon_compliance, i.e. elastic, as in OpenSim).
#pragma once

#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace sinew::forward {

/// Piecewise-linear muscle signals in time (held constant outside the nodes).
class MuscleSignals {
 public:
  /// From a storage: column "<muscle>", "<muscle>.excitation", "<muscle>.activation"
  /// or "/forceset/<muscle>[/activation]". Throws InputError naming a missing muscle.
  static MuscleSignals fromStorage(const models::Storage& s, const std::vector<std::string>& muscles);
  /// From an OpenSim ControlSet .xml (ControlLinear name = muscle or muscle.excitation).
  static MuscleSignals fromControlsXml(const std::string& path, const std::vector<std::string>& muscles);
  /// .xml -> fromControlsXml, else readStorage + fromStorage.
  static MuscleSignals fromFile(const std::string& path, const std::vector<std::string>& muscles);

  Eigen::VectorXd at(double t) const;
  int size() const { return static_cast<int>(nodes_t_.size()); }
  double firstTime() const;

 private:
  std::vector<std::vector<double>> nodes_t_, nodes_v_;  // per muscle
};

/// Tendon model: as the .osim says (ignore_tendon_compliance), or forced.
enum class TendonModel { AsModel, Rigid, Elastic };

struct MuscleForwardOptions {
  /// Elastic: fibre length is a state (Thelen2003 elastic tendon, OpenSim
  /// Thelen2003Muscle), initialised at tendon-fibre equilibrium at start_time.
  /// so_force_model applies to rigid-tendon muscles only.
  TendonModel tendon = TendonModel::AsModel;
  /// Initial fibre lengths [m] of elastic-tendon muscles (dim numMuscles; empty or
  /// NaN entries: tendon-fibre equilibrium at start_time).
  Eigen::VectorXd initial_fiber_lengths;
  double start_time = 0, end_time = 1;
  double output_interval = 0.01;
  double accuracy = 1e-6;            ///< relative/absolute local error per step
  bool activation_dynamics = true;   ///< false: the signals are activations
  /// true: the force model static optimization assumes (OpenSim SO, "physiological"):
  /// T = a F_active(l, v; a = 1) + F_passive with a unclamped (SO activations go
  /// below minimum_activation). false: Thelen2003 forward model, f_V(v; a) with a
  /// clamped to [minimum_activation, 1].
  bool so_force_model = false;
  /// With so_force_model: add the passive fibre force (as `sinew id --passive on`).
  /// Off by default, as `sinew id` and OpenSim SO (T = a F_active only).
  bool so_passive = false;
  /// Optional generalized forces tau(t) (dim numCoordinates, engine coordinate
  /// order) applied as mobility forces, e.g. the reserve actuators of `sinew id`
  /// (RS2020 Eq. 33 residuals). Their power tau.u is added to the work W.
  std::function<Eigen::VectorXd(double)> generalized_forces;
};

struct MuscleForwardResult {
  models::Storage states;   ///< q, u, activations (OpenSim 4 names), muscle work, energies
  int steps = 0, rejected = 0, evaluations = 0;
  double wall_seconds = 0;
  double paths_seconds = 0;  ///< [s] of wall time in Engine::setFrame (NGV path solves + lengthening speeds)
  double work = 0;          ///< [J] by the muscles (and generalized_forces) on the skeleton
  double energy_change = 0; ///< [J] kinetic + gravity, end minus start
  double fiber_work = 0;    ///< [J] by the fibres (= work for rigid tendons)
  double tendon_energy_change = 0;  ///< [J] elastic tendon energy, end minus start
  int elastic_muscles = 0;  ///< muscles with a fibre-length state
  bool interrupted = false; ///< stopped early by requestSimulationStop (simulate.hpp)
  double end_time = 0;      ///< [s] time reached
};

/// Initial q, u (coordinate order of the engine) and activations from a storage:
/// an InitialStates file (3.x names: coordinate, coordinate_u, muscle.activation;
/// or 4.x /jointset/.../value, /speed, /forceset/<m>/activation) or a motion
/// (speeds by a forward difference of the first two frames if absent; degrees if
/// the header says so). The row nearest to `time` is used. Missing activations
/// keep `a`'s input values.
/// `fiber_lengths` (optional, dim numMuscles): <muscle>.fiber_length or
/// /forceset/<m>/fiber_length where present, NaN where absent.
void initialStateFromStorage(const engine::Engine& engine, const models::Storage& s, double time, Eigen::VectorXd& q,
                             Eigen::VectorXd& u, Eigen::VectorXd& a, Eigen::VectorXd* fiber_lengths = nullptr);

/// Generalized forces tau(t) (engine coordinate order) from the reserve columns of
/// a static-optimization force table (`sinew id`: <model>_StaticOptimization_force.sto,
/// column = actuator name, value = optimal_force * control [N m or N]), linear in time.
/// Several actuators on one coordinate add up. Throws InputError naming the file and a
/// missing actuator column or an unknown coordinate.
std::function<Eigen::VectorXd(double)> reserveForcesFromStorage(const engine::Engine& engine, const models::Storage& forces,
                                                                const std::vector<models::CoordinateActuator>& reserves);

MuscleForwardResult simulateMuscleDriven(engine::Engine& engine, const MuscleSignals& controls, const Eigen::VectorXd& q0,
                                         const Eigen::VectorXd& u0, const Eigen::VectorXd& a0,
                                         const MuscleForwardOptions& options);

}  // namespace sinew::forward
