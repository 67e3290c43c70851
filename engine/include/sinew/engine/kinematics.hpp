// Coordinate kinematics from a motion file, reproducing OpenSim's
// preprocessing (InverseDynamicsTool / AnalyzeTool, Storage::pad,
// Storage::lowpassIIR, Signal::Pad, Signal::LowpassIIR, GCVSplineSet(5, ·)):
//
//   1. pad each column (and the time column) by n/2 samples at each end,
//      reflected about the end point and negated (value and slope continuous);
//   2. if the time step is not uniform, resample at the smallest step with an
//      interpolating quintic spline;
//   3. 3rd-order Butterworth low-pass (bilinear transform, pre-warped cutoff),
//      run forwards then backwards (zero phase, −6 dB at the cutoff);
//   4. degrees → radians for rotational coordinates;
//   5. interpolating quintic spline (GCVSPL, error variance 0, Woltring 1986)
//      per coordinate: q, q̇, q̈ at any time in the processed range.
// Steps 1–3 are skipped when no cutoff is given (OpenSim: cutoff < 0).
// See docs/arm26_model.md §12. The splines are Simbody's GCVSPL (SimTK::GCVSPLUtil).
//
// Reference: H.J. Woltring, "A Fortran package for generalized,
// cross-validatory spline smoothing and differentiation", Adv. Eng. Softw.
// 8(2):104–113, 1986.
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "sinew/models/model.hpp"
#include "sinew/models/storage.hpp"
#include "sinew/error.hpp"

namespace sinew::engine {

/// Bad kinematics input (missing column, too few rows, time outside the
/// motion). The message names the motion file and the column or time.
class KinematicsError : public Error {
 public:
  using Error::Error;
};

struct KinematicsOptions {
  /// Low-pass cutoff [Hz]; nullopt = no padding and no filter (raw samples are
  /// splined). 6 Hz is the arm26 setups' value.
  std::optional<double> lowpass_hz = 6.0;
  /// Use a motion's speed columns (/jointset/<joint>/<coord>/speed, as in a
  /// states file) as q̇ instead of differentiating q, when lowpass_hz is
  /// nullopt; see CoordinateTrajectories.
  bool use_speed_columns = true;
  /// Per coordinate (same order as the coordinate names): the value held when
  /// the motion has no column for it (OpenSim's ID tool assumes the default
  /// value). Empty: a missing column is an error.
  std::vector<double> default_values{};
  /// Per coordinate: its range [min, max] (rad or m; empty = unchecked). A motion
  /// read as radians whose rotational column lies far outside its range (or beyond
  /// 4π) while the same numbers as degrees fit it is rejected: the unit flag is
  /// then the likely cause (see checkAngleUnits in kinematics_trajectories.cpp).
  std::vector<std::pair<double, double>> ranges{};
  /// The model's CoordinateCouplerConstraints: a dependent coordinate (when it is
  /// one of the coordinates) takes q_d = f(q_independent...), q̇_d and q̈_d by the
  /// chain rule, as OpenSim's AnalyzeTool assembles it (Model::assemble); the
  /// motion's column for it, if any, is ignored (not unit-checked) and listed in
  /// ignoredColumns(). Its independent coordinates must be among the coordinates.
  std::vector<models::CoordinateCoupler> couplers{};
  /// Per coordinate (same order as the names, or empty): its prescribed function
  /// of time (models::Coordinate::prescribed_function; null = not prescribed):
  /// q = f(t), q̇ = f'(t), q̈ = f''(t) (OpenSim's PrescribedMotion, enforced by
  /// Model::assemble); the motion's column is ignored as for a coupler's dependent.
  std::vector<models::FunctionPtr> prescribed{};
};

// ---------------------------------------------------------------------------
// Building blocks (each one OpenSim routine)
// ---------------------------------------------------------------------------

/// Signal::Pad: prepends x_pad' = 2x₀ − x_{pad−i} and appends 2x_{n−1} − x_{n−2−k}
/// (k = 0 … pad−1). Requires 0 <= pad <= n − 1.
std::vector<double> padByReflection(const std::vector<double>& x, int pad);

/// Coefficients of OpenSim's 3rd-order low-pass Butterworth (Signal::LowpassIIR):
/// bilinear transform of 1/((s+1)(s²+s+1)) with pre-warped ω_a = tan(π f_c T).
/// y_i = Σ b_j x_{i−j} − Σ_{j≥1} a_j y_{i−j}; a[0] = 1.
struct ButterworthCoefficients {
  std::array<double, 4> b{};  ///< numerator (feed-forward)
  std::array<double, 4> a{};  ///< denominator (feedback), a[0] = 1
};
/// If f_c ≥ f_s/2 the cutoff is lowered to 0.49 f_s (as OpenSim does).
ButterworthCoefficients butterworth3Coefficients(double dt, double cutoff_hz);

/// Signal::LowpassIIR: the filter above run forwards then backwards over x
/// (uniform step dt [s]); the first three samples of each pass are copied
/// through unfiltered, exactly as OpenSim does. Requires x.size() >= 4.
std::vector<double> lowpassButterworth3(const std::vector<double>& x, double dt, double cutoff_hz);

/// Interpolating natural quintic spline through (t_i, y_i) (GCVSPL with error
/// variance 0, as OpenSim's GCVSpline(5, …)); copyable, immutable.
class QuinticSpline {
 public:
  /// Requires >= 6 strictly increasing abscissae; throws KinematicsError otherwise
  /// (`what` names the data in the message).
  QuinticSpline(const std::vector<double>& t, const std::vector<double>& y,
                const std::string& what = "spline");
  /// d^order y / dt^order at t (order 0 … 5); t must lie in [t_0, t_{n−1}].
  double eval(double t, int order = 0) const;
  double startTime() const;
  double endTime() const;

 private:
  struct Impl;
  std::shared_ptr<const Impl> impl_;
};

// ---------------------------------------------------------------------------
// The whole pipeline
// ---------------------------------------------------------------------------

/// Coordinate trajectories q(t), q̇(t), q̈(t) from a motion Storage.
///
/// Columns: coordinate `c` is the column labelled `c`, else its OpenSim 4
/// state path `/jointset/<joint>/c/value` (or a shorter tail such as
/// `<joint>/c/value`, `c/value`), as OpenSim's formCompleteStorages /
/// TableUtilities::findStateLabelIndex find them. Other columns
/// (`/forceset/<muscle>/activation`, `.../fiber_length`, ...) are ignored.
/// Speeds: if the motion also has `/jointset/<joint>/c/speed` (a states file,
/// e.g. from `sinew simulate` or OpenSim) and no low-pass filter is asked for
/// (lowpass_hz = nullopt), that column is used as q̇ and its spline's
/// derivative as q̈, instead of differentiating q — as OpenSim's AnalyzeTool
/// does with a states_file, which it never filters. With a filter, q is
/// filtered and differentiated and speed columns are unused, as OpenSim does
/// with a coordinates_file (filtered speeds would be inconsistent with q, and
/// reflection padding distorts them at the ends). Coordinates without a speed
/// column are differentiated in either case.
class CoordinateTrajectories {
 public:
  /// `coordinates`: coordinate names to use, in the order q is returned;
  /// `rotational[i]`: whether column i is an angle (converted if `in_degrees`);
  /// `in_degrees`: whether the motion's angles are in degrees (the caller
  /// decides: header flag or override). Throws KinematicsError naming the file
  /// (Storage::source_file) and column if a column is missing, or if there are
  /// fewer than 6 rows.
  CoordinateTrajectories(const models::Storage& motion, const std::vector<std::string>& coordinates,
                         const std::vector<bool>& rotational, bool in_degrees,
                         const KinematicsOptions& options = {});

  int size() const;                                  ///< number of coordinates
  const std::vector<std::string>& names() const;     ///< coordinate names (dim size())
  /// Coordinates the motion had no column for (held at KinematicsOptions::default_values).
  const std::vector<std::string>& missingCoordinates() const { return missing_; }
  /// Motion columns that are neither a coordinate's value nor its speed (e.g.
  /// markers or ground reactions in an IK file): not used; the caller says so once.
  const std::vector<std::string>& unusedColumns() const { return unused_; }
  /// Motion columns of coupled (dependent) or prescribed coordinates: their values
  /// come from the coupler's f or the prescribed function, not from the motion.
  const std::vector<std::string>& ignoredColumns() const { return ignored_; }
  /// Coordinates whose q is derived (a coupler's dependent, or prescribed).
  const std::vector<std::string>& derivedCoordinates() const { return derived_names_; }
  std::optional<double> lowpassHz() const;           ///< cutoff actually used (nullopt = none)
  /// Whether coordinate i's q̇ comes from the motion's speed column.
  bool speedFromMotion(int i) const;

  /// Time range of the motion as read (not padded) [s].
  double startTime() const;
  double endTime() const;

  /// OpenSim's analysis frames: the processed (padded/resampled/filtered)
  /// sample times from the last one at or before startTime() to the last one
  /// at or before endTime() (Storage::findIndex semantics; for the arm26
  /// motions this gives −2e-7 … 0.9999994 s, as OpenSim's output files show).
  std::vector<double> sampleTimes() const;
  /// As sampleTimes() within [t0, t1] ∩ [startTime(), endTime()] (OpenSim's
  /// time_range); throws KinematicsError if the range misses the motion.
  std::vector<double> sampleTimes(double t0, double t1) const;
  /// All processed sample times, padding included.
  const std::vector<double>& processedTimes() const;
  /// Processed samples of coordinate i (radians for rotational ones), aligned
  /// with processedTimes().
  const std::vector<double>& processedValues(int i) const;

  /// q, q̇, q̈ (dim size()) at t [s] from the quintic splines. t must lie in the
  /// processed range (padding included); throws KinematicsError otherwise.
  void eval(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;

  /// OpenSim StaticOptimization's target accelerations (dim size()): the
  /// derivative of a second interpolating quintic spline fitted through the
  /// speeds q̇(t_k) at all processed sample times (AnalyzeTool states →
  /// GCVSplineSet(5, states) → derivative). Differs from eval()'s q̈ by the
  /// spline's interpolation error only; use it to reproduce OpenSim's SO.
  void evalSpeedSplineAcceleration(double t, Eigen::VectorXd& qdd) const;

 private:
  void checkInRange(double t) const;  // throws KinematicsError outside the processed range
  // Overwrites the derived coordinates' q, q̇, q̈ (couplers' chain rule; prescribed f(t)).
  void applyDerived(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, Eigen::VectorXd& qdd) const;
  struct Derived {
    int coordinate = -1;
    int coupler = -1;  // index into couplers_ (-1: prescribed)
    std::vector<int> independents{};
    models::FunctionPtr prescribed{};
  };
  std::vector<models::CoordinateCoupler> couplers_;
  std::vector<Derived> derived_;
  std::vector<std::string> derived_names_;
  std::vector<std::string> ignored_;

  std::vector<std::string> names_;
  std::vector<std::string> missing_;
  std::vector<std::string> unused_;
  std::optional<double> lowpass_hz_;
  std::string source_;
  double start_time_ = 0, end_time_ = 0;
  std::vector<double> times_;                 // processed
  std::vector<std::vector<double>> values_;   // processed, per coordinate
  std::vector<QuinticSpline> splines_;
  std::vector<QuinticSpline> speed_splines_;  // through q̇(t_k), for evalSpeedSplineAcceleration
  std::vector<bool> speed_from_motion_;       // per coordinate: speed_splines_ fit the motion's speed column
};

class Engine;

/// The trajectories of `motion` for the coordinates of `e`, preprocessed as
/// every Sinew tool does (the one place that builds KinematicsOptions from a
/// model): default values for absent columns, range checks (the unit check),
/// couplers' dependents and prescribed coordinates from their functions, a
/// states file's speeds unless the model has Ball/Free rotations (their u is not
/// q̇), the given low-pass (nullopt: none). Throws KinematicsError naming the
/// motion file and column. Defined in pipeline.cpp.
CoordinateTrajectories motionTrajectories(const Engine& e, const models::Storage& motion, bool in_degrees,
                                          std::optional<double> lowpass_hz);

}  // namespace sinew::engine
