// The `sinew id` pipeline on one model and motion: kinematics (OpenSim
// preprocessing) -> per frame: NGV muscle paths, lengths, speeds, exact moment
// arms, inverse dynamics -> static optimization (Ipopt, all frames) -> joint
// reactions with the optimized muscle forces. Results are OpenSim-style tables.
#pragma once

#include <sinew/engine/joint_reactions.hpp>
#include <sinew/models/external_loads.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <optional>
#include <string>
#include <vector>

namespace sinew::engine {

struct PipelineOptions {
  std::optional<double> lowpass_hz = 6.0;   ///< nullopt = no filter
  std::optional<double> start_time, end_time;
  bool run_static_optimization = true;
  bool physiological = true;                ///< force-length-velocity on (OpenSim use_muscle_physiology)
  bool passive = false;                     ///< passive fibre force in SO (off = OpenSim: SO overrides muscle force with a·F_active)
  double exponent = 2;                      ///< SO activation exponent
  std::vector<models::CoordinateActuator> reserves;
  std::vector<ReactionRequest> reactions{{"all", ReactionBody::Child, ReactionFrame::Ground}};
  /// OpenSim ExternalLoads (ground reactions) applied in ID, SO and reactions.
  std::optional<models::ExternalLoads> external_loads;
  /// OpenSim's one-sided (quadrant) and finite WrapCylinder (EngineOptions); off:
  /// quadrant as a start hint, infinite cylinders (smooth lengths).
  bool opensim_cylinders = false;
  /// SO with Ipopt on every frame (the exact QP of so_qp.hpp is the default for exponent 2).
  bool so_ipopt_only = false;
};

struct PipelineTiming {
  double kinematics = 0, paths = 0, inverse_dynamics = 0, static_optimization = 0, ipopt = 0,
         reactions = 0, total = 0;  ///< [s]
  double so_qp = 0;                 ///< [s] of static_optimization in the exact QP pass
};

/// A wrap object skipped because a segment end point lay inside it (the path
/// then ignores it in that frame): how often, per muscle and wrap object.
struct WrapSkip {
  std::string muscle, wrap_object;
  int frames = 0;          ///< frames in which it was skipped
  double first_time = 0;   ///< [s] the first of them
};

struct PipelineResult {
  std::string model_name;
  models::Storage inverse_dynamics;           ///< <coord>_moment / _force
  models::Storage length, lengthening_speed, fiber_length, pennation_angle;
  std::vector<models::Storage> moment_arms;   ///< one per coordinate, named MomentArm_<coord>
  models::Storage wrapping_diagnostics;
  models::Storage so_activation, so_force;    ///< empty when SO did not run
  models::Storage reactions;                  ///< JointReaction_ReactionLoads
  std::vector<WrapAssignment> assignments;
  std::vector<std::string> warnings;
  int frames = 0;
  std::vector<double> path_failure_times;     ///< frames where a path did not converge
  std::vector<WrapSkip> wrap_skips;           ///< per (muscle, wrap object) skipped at least once
  std::vector<double> so_failure_times;
  std::vector<std::string> so_failure_messages;
  bool so_ran = false;
  int so_qp_frames = 0;                       ///< SO frames solved by the exact QP (the rest by Ipopt)
  double max_path_error = 0;
  int max_newton_iterations = 0;
  std::optional<double> lowpass_hz;
  PipelineTiming timing;
};

/// Runs everything. `in_degrees`: whether the motion's angles are in degrees.
/// Throws InputError / KinematicsError / ModelError (naming file, column,
/// coordinate) before any computation when inputs do not fit together.
PipelineResult runPipeline(const models::Model& model, const models::Storage& motion, bool in_degrees,
                           const PipelineOptions& options);

/// Writes every table of `r` into `dir` (created if needed) as .sto or .csv:
/// inverse_dynamics, <model>_MuscleAnalysis_{Length,LengtheningSpeed,FiberLength,
/// PennationAngle,MomentArm_<coord>}, Wrapping_diagnostics,
/// <model>_StaticOptimization_{activation,force}, JointReaction_ReactionLoads,
/// plus summary.json (text given). The files land together or not at all
/// (models::StagedFiles): a failure leaves the previous results and nothing
/// half-written. Returns the file names written (= pipelineOutputNames).
std::vector<std::string> writePipelineOutputs(const PipelineResult& r, const std::string& dir, bool csv,
                                              const std::string& summary_json);

/// The file names writePipelineOutputs writes for `r`, summary.json last.
std::vector<std::string> pipelineOutputNames(const PipelineResult& r, bool csv);

}  // namespace sinew::engine
