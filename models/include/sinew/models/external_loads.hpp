// OpenSim ExternalLoads (e.g. ground reaction forces): an XML file
//   <OpenSimDocument><ExternalLoads><objects><ExternalForce name=...>
// naming a data file (.mot/.sto) and, per force, which of its columns hold the
// force, its point of application and a free torque. No Simbody types; the
// engine applies the forces (sinew/engine/external_loads.hpp).
//
// Rules, as OpenSim 4.x (opensim-core ExternalForce.cpp, ExternalLoads.cpp,
// Storage.cpp):
//  * Identifier -> columns: every data column whose label *begins with* the
//    identifier (Storage::getColumnIndicesForIdentifier, a prefix match; "time"
//    is not a data column here). There must be exactly 3; they are the x, y, z
//    components in file order ("ground_force_v" -> ground_force_vx, _vy, _vz;
//    it does not match "1_ground_force_vx"). An empty identifier means "not
//    applied" (no point: force at the applied body's origin; no torque). A force
//    with neither force nor torque, or a point without a force, is an error.
//  * Frames: the force and the torque are expressed in force_expressed_in_body,
//    the point in point_expressed_in_body (OpenSim: torque also uses
//    force_expressed_in_body). Defaults "ground".
//  * Interpolation (ExternalForce::extendConnectToModel): 1 data row ->
//    Constant; 2 or 3 rows -> PiecewiseLinearFunction (linear extrapolation
//    with the end segments' slopes); >= 4 rows -> GCVSpline(degree 3, error
//    variance 0), i.e. Woltring's GCVSPL natural cubic smoothing spline with the
//    smoothing parameter chosen for zero error variance, which is the natural
//    cubic *interpolating* spline (tests/engine/external_loads_engine_test.cpp
//    compares with SimTK::SplineFitter::fitFromErrorVariance(3, t, y, 0) on the
//    1501-row gait GRF: equal to 1e-9 of the column's range, inside the range
//    and 0.02 s beyond both ends). Sinew uses that natural cubic interpolating
//    spline (second derivative 0 at both ends). Evaluating at a data time gives
//    that row's value exactly.
//  * Outside the data's time range OpenSim neither errors nor clamps: a natural
//    spline continues as the straight line of its end value and end slope
//    (GCVSPL: polynomial of degree m-1 = 1 outside the knots), and
//    PiecewiseLinearFunction extrapolates its end segments. Sinew does the same.
//  * Data file: `datafile`, relative paths resolved against the XML file's
//    folder (OpenSim first tries the working directory, then the XML's folder;
//    Sinew only the XML's folder, or an absolute path). '\' is read as '/'.
//  * external_loads_model_kinematics_file / lowpass_cutoff_frequency_for_load_kinematics
//    are read and kept, but OpenSim >= 4.2 ignores them (warning "option is not
//    supported anymore", opensim-core #2770); Sinew adds a warning too.
//    Earlier tools (AbstractTool::createExternalLoads, OpenSim <= 4.1) low-pass
//    filtered those kinematics (pad, lowpassIIR at the cutoff) and re-expressed
//    ground points in the applied body (ExternalLoads::
//    transformPointsExpressedInGroundToAppliedBodies) before the analysis.
//  * A force whose isDisabled is true (or appliesForce false) is kept with
//    enabled = false and applies nothing.
#pragma once

#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include <array>
#include <string>
#include <vector>

namespace sinew::models {

struct ExternalForce {
  std::string name;
  std::string applied_to_body;
  std::string force_expressed_in_body = "ground";
  std::string point_expressed_in_body = "ground";
  std::string force_identifier;   // empty: no force
  std::string point_identifier;   // empty: force at the applied body's origin
  std::string torque_identifier;  // empty: no torque
  std::string data_source_name;   // as in the file (informative; "Unassigned" usually)
  bool enabled = true;
  // Columns of ExternalLoads::data (x, y, z), -1 when not applied. Filled by
  // ExternalLoads::resolve().
  std::array<int, 3> force_columns{-1, -1, -1};
  std::array<int, 3> point_columns{-1, -1, -1};
  std::array<int, 3> torque_columns{-1, -1, -1};

  bool appliesForce() const { return !force_identifier.empty(); }
  bool specifiesPoint() const { return !point_identifier.empty(); }
  bool appliesTorque() const { return !torque_identifier.empty(); }
};

struct ExternalLoadSample {
  Vec3 force{0, 0, 0};   // [N] in force_expressed_in_body (0 if no force)
  Vec3 point{0, 0, 0};   // [m] in point_expressed_in_body (0 if no point)
  Vec3 torque{0, 0, 0};  // [N·m] in force_expressed_in_body (0 if no torque)
};

struct ExternalLoads {
  std::string name;
  std::string source_file;      // the XML file ("" when built in code)
  std::string datafile;         // as written in the XML
  std::string datafile_path;    // resolved path that was read
  std::string model_kinematics_file;  // external_loads_model_kinematics_file, as written ("" if absent)
  double lowpass_cutoff_frequency_for_load_kinematics = -1;  // -1: none / absent
  Storage data;                 // the force data (columns used by the forces)
  std::vector<ExternalForce> forces;
  std::vector<std::string> warnings;

  // Matches identifiers to columns of `data` and builds the interpolants.
  // readExternalLoads() calls it; call it again after editing `data` or
  // `forces` in code. Throws ParseError naming the data file, the force and the
  // missing column(s) (or: more than 3 columns match, no force nor torque,
  // point without force, no data rows).
  void resolve();

  // Force, point and torque of forces[i] at time t (see interpolation rules
  // above). Requires resolve(). Disabled forces are sampled all the same.
  ExternalLoadSample sample(size_t i, double t) const;

  int findForce(const std::string& force_name) const;  // -1 if absent

  // Interpolant of one data column (natural cubic spline: second derivatives
  // at the rows; linear / constant for < 4 rows). Indexed by column; empty for
  // columns no force uses.
  std::vector<std::vector<double>> second_derivatives;
  double valueAt(int column, double t) const;
};

// Reads the ExternalLoads XML and its data file. Throws ParseError naming the
// file: malformed XML, no <ExternalLoads>, a force without applied_to_body,
// missing or unreadable datafile, identifiers not matching 3 columns.
ExternalLoads readExternalLoads(const std::string& xml_path);

// ParseError unless applied_to_body, force_expressed_in_body and (when a point
// is given) point_expressed_in_body of every force are the model's ground or
// one of its bodies; the message names the force, the property and lists the
// model's bodies. (OpenSim errors for applied_to_body but only warns and uses
// ground for an unknown *_expressed_in_body; Sinew rejects all three.)
void checkExternalLoads(const ExternalLoads& loads, const Model& model);

}  // namespace sinew::models
