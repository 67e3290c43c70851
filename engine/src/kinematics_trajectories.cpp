// OpenSim's motion-file preprocessing (InverseDynamicsTool::run with
// Storage::pad, Storage::lowpassIIR, Storage::resample, GCVSplineSet(5, ·)):
// see kinematics.hpp and docs/arm26_model.md §12.
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "sinew/engine/kinematics.hpp"

namespace sinew::engine {
namespace {

constexpr double kSimTKEps = 2.220446049250313e-16;  // SimTK::Eps (Storage::lowpassIIR test)
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr size_t kMaxResampleRows = 1000000;         // guard against absurd time steps
// Largest |coordinate| or |speed| read from a motion: 1e6 degrees is 2,778 turns;
// anything larger is a unit or file error (and loses the precision of sin/cos).
constexpr double kMaxCoordinateMagnitude = 1e6;

std::string describe(const models::Storage& s) {
  if (!s.source_file.empty()) return s.source_file;
  return "motion '" + s.name + "'";
}

double minTimeStep(const std::vector<double>& t) {
  double dt = std::numeric_limits<double>::infinity();
  for (size_t i = 1; i < t.size(); ++i) dt = std::min(dt, t[i] - t[i - 1]);
  return dt;
}

// Storage::findIndex: last sample at or before t (0 if t precedes all samples).
size_t findIndex(const std::vector<double>& times, double t) {
  size_t i = 0;
  while (i < times.size() && !(t < times[i])) ++i;
  return i == 0 ? 0 : i - 1;
}

// Whether `label` is the state path of coordinate `coord`'s `leaf` (value or
// speed): /jointset/<joint>/<coord>/<leaf> or any shorter tail of it
// (<joint>/<coord>/<leaf>, <coord>/<leaf>) — the forms OpenSim's
// TableUtilities::findStateLabelIndex accepts for 4.0 and its betas.
// A rotational column read as radians that lies far outside its coordinate's range
// (more than 1 rad beyond it, or beyond 4π) while the same numbers read as degrees
// would fit the range (0.2 rad slack) is almost surely in degrees with a wrong
// or missing inDegrees flag: an error before any work, naming column and amount.
// Derived coordinates (`skip`: a coupler's dependent, prescribed) are not checked:
// their columns are not used.
void checkAngleUnits(const std::string& source, const std::vector<std::string>& names, const std::vector<bool>& rotational,
                     bool in_degrees, const KinematicsOptions& options, const std::vector<std::vector<double>>& cols,
                     const std::vector<bool>& skip) {
  if (in_degrees || options.ranges.size() != names.size()) return;
  constexpr double kDeg = 180.0 / M_PI;
  for (size_t i = 0; i < names.size() && i < cols.size(); ++i) {
    if (!rotational[i] || cols[i].empty() || skip[i]) continue;
    const auto [mn, mx] = std::minmax_element(cols[i].begin(), cols[i].end());
    const double lo = *mn, hi = *mx, peak = std::max(std::abs(lo), std::abs(hi));
    const auto [r0, r1] = options.ranges[i];
    const bool has_range = r0 > -1e299 && r1 < 1e299 && r1 > r0;
    const double beyond = has_range ? std::max({r0 - lo, hi - r1, 0.0}) : 0.0;
    const bool fits_as_degrees = has_range ? (lo / kDeg >= r0 - 0.2 && hi / kDeg <= r1 + 0.2) : peak / kDeg <= 2 * M_PI;
    if (!((peak > 4 * M_PI || beyond > 1.0) && fits_as_degrees)) continue;
    std::ostringstream msg;
    msg << source << ": column '" << names[i] << "' reaches " << (std::abs(hi) >= std::abs(lo) ? hi : lo)
        << " rad (" << (std::abs(hi) >= std::abs(lo) ? hi : lo) * kDeg << " deg)";
    if (has_range) msg << ", " << beyond << " rad outside its range [" << r0 << ", " << r1 << "] rad";
    msg << "; the motion is read as radians, but its numbers fit the range as degrees: the unit flag is the likely "
           "cause (inDegrees=no in the header, or a .sto without it; --in-degrees yes reads degrees)";
    throw KinematicsError(msg.str());
  }
}

bool isStatePathOf(const std::string& label, const std::string& coord, const std::string& leaf) {
  const std::string tail = coord + "/" + leaf;
  if (label == tail) return true;
  return label.size() > tail.size() + 1 && label.compare(label.size() - tail.size(), tail.size(), tail) == 0 &&
         label[label.size() - tail.size() - 1] == '/';
}

// Column of coordinate `coord`: for "value", the plain name first (as OpenSim's
// SimbodyEngine::formCompleteStorages), else its state path; for "speed", the
// state path only. -1 if absent; throws if two state-path columns match.
int coordinateColumn(const models::Storage& s, const std::string& source, const std::string& coord,
                     const std::string& leaf) {
  if (leaf == "value")
    if (const int c = s.columnIndex(coord); c >= 0) return c;
  int found = -1;
  for (size_t c = 0; c < s.labels.size(); ++c) {
    if (!isStatePathOf(s.labels[c], coord, leaf)) continue;
    if (found >= 0) {
      std::ostringstream msg;
      msg << source << ": columns '" << s.labels[static_cast<size_t>(found)] << "' and '" << s.labels[c]
          << "' are both the " << leaf << " of coordinate '" << coord << "'";
      throw KinematicsError(msg.str());
    }
    found = static_cast<int>(c);
  }
  return found;
}

std::vector<double> columnValues(const models::Storage& s, const std::string& source, size_t c) {
  std::vector<double> col(s.time.size());
  for (size_t r = 0; r < s.time.size(); ++r) {
    if (c >= s.data[r].size()) {
      std::ostringstream msg;
      msg << source << ": row " << r + 1 << " has no value for column '" << s.labels[c] << "'";
      throw KinematicsError(msg.str());
    }
    col[r] = s.data[r][c];
    // A finite but absurd value (1e200 degrees) would overflow in the splines
    // and surface later as "NaN or infinity" without naming the file (issue 24).
    if (!(std::abs(col[r]) <= kMaxCoordinateMagnitude)) {
      std::ostringstream msg;
      msg << source << ": row " << r + 1 << " (t = " << s.time[r] << "), column '" << s.labels[c] << "': value "
          << col[r] << " is not a plausible coordinate (expected a finite |value| <= " << kMaxCoordinateMagnitude
          << " in degrees, radians or metres)";
      throw KinematicsError(msg.str());
    }
  }
  return col;
}

}  // namespace

CoordinateTrajectories::CoordinateTrajectories(const models::Storage& motion,
                                               const std::vector<std::string>& coordinates,
                                               const std::vector<bool>& rotational,
                                               bool in_degrees, const KinematicsOptions& options)
    : names_(coordinates), lowpass_hz_(options.lowpass_hz), source_(describe(motion)) {
  if (rotational.size() != coordinates.size()) {
    std::ostringstream msg;
    msg << source_ << ": " << coordinates.size() << " coordinates but " << rotational.size()
        << " rotational flags";
    throw KinematicsError(msg.str());
  }
  if (lowpass_hz_ && !(*lowpass_hz_ > 0 && std::isfinite(*lowpass_hz_))) {
    std::ostringstream msg;
    msg << source_ << ": low-pass cutoff must be a positive frequency [Hz], got " << *lowpass_hz_;
    throw KinematicsError(msg.str());
  }
  const size_t n = motion.time.size();
  if (n < 6) {
    std::ostringstream msg;
    msg << source_ << ": at least 6 rows are needed for quintic splines, got " << n;
    throw KinematicsError(msg.str());
  }
  for (size_t i = 1; i < n; ++i)
    if (!(motion.time[i] > motion.time[i - 1])) {
      std::ostringstream msg;
      msg << source_ << ": time must increase strictly, row " << i + 1 << " has t = "
          << motion.time[i] << " after " << motion.time[i - 1];
      throw KinematicsError(msg.str());
    }
  start_time_ = motion.time.front();
  end_time_ = motion.time.back();

  // Columns by name: `<coord>` or its state path /jointset/<joint>/<coord>/value;
  // speeds from /jointset/<joint>/<coord>/speed when present (a states file) and
  // nothing is filtered — OpenSim's AnalyzeTool with a states_file. With a
  // low-pass filter the coordinates are filtered and differentiated, speed
  // columns unused (OpenSim's coordinates_file: the filter "does not apply to
  // states_file or speeds_file", and formCompleteStorages differentiates q).
  const bool take_speeds = options.use_speed_columns && !lowpass_hz_;
  // Derived coordinates: a coupler's dependent (q_d = f(q_i...)) or prescribed (f(t)).
  std::vector<bool> derived(coordinates.size(), false);
  auto coordIndex = [&](const std::string& n) {
    for (size_t j = 0; j < coordinates.size(); ++j)
      if (coordinates[j] == n) return static_cast<int>(j);
    return -1;
  };
  if (!options.prescribed.empty() && options.prescribed.size() != coordinates.size()) {
    std::ostringstream msg;
    msg << source_ << ": " << coordinates.size() << " coordinates but " << options.prescribed.size()
        << " prescribed-function slots";
    throw KinematicsError(msg.str());
  }
  for (size_t i = 0; i < options.prescribed.size(); ++i)
    if (options.prescribed[i]) {
      Derived d;
      d.coordinate = static_cast<int>(i);
      d.prescribed = options.prescribed[i];
      derived_.push_back(d);
      derived[i] = true;
    }
  for (const models::CoordinateCoupler& cp : options.couplers) {
    const int dc = coordIndex(cp.dependent);
    if (dc < 0 || derived[static_cast<size_t>(dc)]) continue;  // not analysed, or prescribed (takes precedence)
    Derived d;
    d.coordinate = dc;
    d.coupler = static_cast<int>(couplers_.size());
    for (const std::string& n : cp.independentNames()) {
      const int ic = coordIndex(n);
      if (ic < 0) {
        std::ostringstream msg;
        msg << source_ << ": CoordinateCouplerConstraint '" << cp.name << "': independent coordinate '" << n
            << "' is not among the analysed coordinates";
        throw KinematicsError(msg.str());
      }
      d.independents.push_back(ic);
    }
    couplers_.push_back(cp);
    derived_.push_back(d);
    derived[static_cast<size_t>(dc)] = true;
  }
  // A dependent whose independent is itself derived must come after it.
  std::stable_sort(derived_.begin(), derived_.end(), [&](const Derived& a, const Derived& b) {
    return a.coupler < 0 && b.coupler >= 0;
  });
  for (const Derived& d : derived_) derived_names_.push_back(coordinates[static_cast<size_t>(d.coordinate)]);
  std::vector<std::vector<double>> cols;
  std::vector<std::optional<std::vector<double>>> speeds(coordinates.size());
  // A motion with none of the coordinates is the wrong file: an error, not defaults.
  bool any_found = false;
  for (const std::string& name : coordinates) any_found |= coordinateColumn(motion, source_, name, "value") >= 0;
  for (size_t i = 0; i < coordinates.size(); ++i) {
    const std::string& name = coordinates[i];
    const int c = coordinateColumn(motion, source_, name, "value");
    if (derived[i]) {  // values filled in below from f; the motion's column is ignored
      if (c >= 0) ignored_.push_back(motion.labels[static_cast<size_t>(c)]);
      cols.emplace_back(n, 0.0);
      continue;
    }
    if (c < 0 && i < options.default_values.size() && any_found) {
      // OpenSim's InverseDynamicsTool: "coordinate file does not contain
      // coordinate ... Assuming default value" (a constant function).
      const double d = options.default_values[i];
      cols.emplace_back(n, in_degrees && rotational[i] ? d * 180.0 / M_PI : d);
      missing_.push_back(name);
      continue;
    }
    if (c < 0) {
      std::ostringstream msg;
      msg << source_ << ": no column for coordinate '" << name << "' (expected '" << name
          << "' or '/jointset/<joint>/" << name << "/value'; columns:";
      constexpr size_t kShown = 12;
      for (size_t l = 0; l < motion.labels.size() && l < kShown; ++l) msg << " " << motion.labels[l];
      if (motion.labels.size() > kShown) msg << " ... (" << motion.labels.size() << " in all)";
      msg << ")";
      throw KinematicsError(msg.str());
    }
    cols.push_back(columnValues(motion, source_, static_cast<size_t>(c)));
    if (take_speeds)
      if (const int u = coordinateColumn(motion, source_, name, "speed"); u >= 0)
        speeds[i] = columnValues(motion, source_, static_cast<size_t>(u));
  }
  {
    std::vector<char> used(motion.labels.size(), 0);
    for (const std::string& name : coordinates)
      for (const char* leaf : {"value", "speed"})
        if (const int c = coordinateColumn(motion, source_, name, leaf); c >= 0) used[static_cast<size_t>(c)] = 1;
    for (size_t c = 0; c < motion.labels.size(); ++c)
      if (!used[c]) unused_.push_back(motion.labels[c]);
  }
  checkAngleUnits(source_, coordinates, rotational, in_degrees, options, cols, derived);
  speed_from_motion_.resize(coordinates.size());
  for (size_t i = 0; i < coordinates.size(); ++i) speed_from_motion_[i] = speeds[i].has_value();
  times_ = motion.time;

  if (lowpass_hz_) {
    // 1. Storage::pad(n/2): reflect-and-negate time and every column
    const int pad = static_cast<int>(n / 2);
    times_ = padByReflection(times_, pad);
    for (auto& c : cols) c = padByReflection(c, pad);

    // 2. Storage::lowpassIIR: resample at the smallest step if not uniform
    double dt = minTimeStep(times_);
    const double avg_dt = (times_.back() - times_.front()) / static_cast<double>(times_.size() - 1);
    if (avg_dt - dt > kSimTKEps) {
      if ((times_.back() - times_.front()) / dt > static_cast<double>(kMaxResampleRows)) {
        std::ostringstream msg;
        msg << source_ << ": smallest time step " << dt << " s would need more than "
            << kMaxResampleRows << " resampled rows";
        throw KinematicsError(msg.str());
      }
      // Storage::resample(dt, 5) → GCVSplineSet::constructStorage: x = x_min; x <= x_max; x += dt
      std::vector<double> t_new;
      for (double x = times_.front(); x <= times_.back(); x += dt) t_new.push_back(x);
      for (size_t i = 0; i < cols.size(); ++i) {
        const QuinticSpline s(times_, cols[i], source_ + " column '" + names_[i] + "' (resampling)");
        std::vector<double> y(t_new.size());
        for (size_t k = 0; k < t_new.size(); ++k) y[k] = s.eval(t_new[k]);
        cols[i] = std::move(y);
      }
      times_ = std::move(t_new);
    }
    // 3. Signal::LowpassIIR forwards and backwards, per column. A cutoff at or
    // above Nyquist is an error: OpenSim silently lowers it to 0.49 f_s, so the
    // value recorded in the outputs would not be the one used (issue 24).
    if (*lowpass_hz_ >= 0.5 / dt) {
      std::ostringstream msg;
      msg << source_ << ": low-pass cutoff " << *lowpass_hz_ << " Hz is at or above the Nyquist frequency "
          << 0.5 / dt << " Hz of the motion (time step " << dt << " s); expected a cutoff below "
          << 0.5 / dt << " Hz, or --lowpass none";
      throw KinematicsError(msg.str());
    }
    for (auto& c : cols) c = lowpassButterworth3(c, dt, *lowpass_hz_);
  }

  // 4. degrees → radians for rotational coordinates (and their speeds)
  if (in_degrees)
    for (size_t i = 0; i < cols.size(); ++i)
      if (rotational[i]) {
        for (double& v : cols[i]) v *= kDegToRad;
        if (speeds[i])
          for (double& v : *speeds[i]) v *= kDegToRad;
      }

  // 4b. derived coordinates at the processed samples: couplers' f of the processed
  // independents (in order, so a chain sees its inner dependents), prescribed f(t).
  for (const Derived& d : derived_) {
    std::vector<double>& col = cols[static_cast<size_t>(d.coordinate)];
    col.resize(times_.size());
    for (size_t k = 0; k < times_.size(); ++k) {
      if (d.coupler < 0) {
        col[k] = d.prescribed->value(times_[k]);
        continue;
      }
      std::vector<double> x;
      for (int ic : d.independents) x.push_back(cols[static_cast<size_t>(ic)][k]);
      col[k] = couplers_[static_cast<size_t>(d.coupler)].value(x);
    }
  }

  // 5. interpolating quintic spline per coordinate
  values_ = std::move(cols);
  splines_.reserve(values_.size());
  for (size_t i = 0; i < values_.size(); ++i)
    splines_.emplace_back(times_, values_[i], source_ + " column '" + names_[i] + "'");

  // speeds at the samples, splined again (OpenSim SO's states spline set):
  // the motion's own speed column where it has one (AnalyzeTool with a states
  // file), else q̇ of the coordinate spline.
  speed_splines_.reserve(values_.size());
  for (size_t i = 0; i < values_.size(); ++i) {
    std::vector<double> u(times_.size());
    if (speeds[i]) {
      u = std::move(*speeds[i]);
    } else {
      for (size_t k = 0; k < times_.size(); ++k) u[k] = splines_[i].eval(times_[k], 1);
    }
    speed_splines_.emplace_back(times_, u, source_ + " speed of '" + names_[i] + "'");
  }
}

bool CoordinateTrajectories::speedFromMotion(int i) const {
  return speed_from_motion_.at(static_cast<size_t>(i));
}

int CoordinateTrajectories::size() const { return static_cast<int>(names_.size()); }
const std::vector<std::string>& CoordinateTrajectories::names() const { return names_; }
std::optional<double> CoordinateTrajectories::lowpassHz() const { return lowpass_hz_; }
double CoordinateTrajectories::startTime() const { return start_time_; }
double CoordinateTrajectories::endTime() const { return end_time_; }
const std::vector<double>& CoordinateTrajectories::processedTimes() const { return times_; }
const std::vector<double>& CoordinateTrajectories::processedValues(int i) const {
  return values_.at(static_cast<size_t>(i));
}

std::vector<double> CoordinateTrajectories::sampleTimes() const {
  return sampleTimes(start_time_, end_time_);
}

// InverseDynamicsTool: start/final time clamped to the data, then
// Storage::findIndex for the first and last frame.
std::vector<double> CoordinateTrajectories::sampleTimes(double t0, double t1) const {
  if (!(t0 <= t1) || t0 > end_time_ || t1 < start_time_) {
    std::ostringstream msg;
    msg << source_ << ": time range [" << t0 << ", " << t1 << "] s is outside the motion's ["
        << start_time_ << ", " << end_time_ << "] s";
    throw KinematicsError(msg.str());
  }
  const size_t i0 = findIndex(times_, std::max(t0, start_time_));
  const size_t i1 = findIndex(times_, std::min(t1, end_time_));
  return std::vector<double>(times_.begin() + static_cast<long>(i0),
                             times_.begin() + static_cast<long>(i1) + 1);
}

void CoordinateTrajectories::checkInRange(double t) const {
  const double span = times_.back() - times_.front();
  const double tol = 1e-12 * std::max(1.0, span);
  if (!(t >= times_.front() - tol && t <= times_.back() + tol)) {
    std::ostringstream msg;
    msg << source_ << ": kinematics requested at t = " << t << " s, outside the processed range ["
        << times_.front() << ", " << times_.back() << "] s";
    throw KinematicsError(msg.str());
  }
}

void CoordinateTrajectories::evalSpeedSplineAcceleration(double t, Eigen::VectorXd& qdd) const {
  checkInRange(t);
  qdd.resize(size());
  for (int i = 0; i < size(); ++i) qdd[i] = speed_splines_[static_cast<size_t>(i)].eval(t, 1);
  if (derived_.empty()) return;
  Eigen::VectorXd q, qd, unused;
  eval(t, q, qd, unused);
  applyDerived(t, q, qd, qdd);
}

// q_d = f(x), q̇_d = Σ_k ∂f/∂x_k ẋ_k, q̈_d = Σ_k ∂f/∂x_k ẍ_k + Σ_kl ∂²f/∂x_k∂x_l ẋ_k ẋ_l
// (x the independents); prescribed: f(t), f'(t), f''(t).
void CoordinateTrajectories::applyDerived(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                                          Eigen::VectorXd& qdd) const {
  for (const Derived& d : derived_) {
    const int c = d.coordinate;
    if (d.coupler < 0) {
      q[c] = d.prescribed->value(t);
      qd[c] = d.prescribed->derivative(t, 1);
      qdd[c] = d.prescribed->derivative(t, 2);
      continue;
    }
    const models::CoordinateCoupler& cp = couplers_[static_cast<size_t>(d.coupler)];
    const size_t n = d.independents.size();
    std::vector<double> x(n), xd(n), xdd(n);
    for (size_t k = 0; k < n; ++k) {
      x[k] = q[d.independents[k]];
      xd[k] = qd[d.independents[k]];
      xdd[k] = qdd[d.independents[k]];
    }
    double v = 0, a = 0;
    for (size_t k = 0; k < n; ++k) {
      const double g = cp.partial(x, static_cast<int>(k));
      v += g * xd[k];
      a += g * xdd[k];
      for (size_t l = 0; l < n; ++l) a += cp.partial2(x, static_cast<int>(k), static_cast<int>(l)) * xd[k] * xd[l];
    }
    q[c] = cp.value(x);
    qd[c] = v;
    qdd[c] = a;
  }
}

void CoordinateTrajectories::eval(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd,
                                  Eigen::VectorXd& qdd) const {
  checkInRange(t);
  const int nc = size();
  q.resize(nc);
  qd.resize(nc);
  qdd.resize(nc);
  for (int i = 0; i < nc; ++i) {
    const QuinticSpline& s = splines_[static_cast<size_t>(i)];
    q[i] = s.eval(t, 0);
    if (speed_from_motion_[static_cast<size_t>(i)]) {
      // the motion's speeds are the speeds; their derivative the accelerations
      const QuinticSpline& su = speed_splines_[static_cast<size_t>(i)];
      qd[i] = su.eval(t, 0);
      qdd[i] = su.eval(t, 1);
    } else {
      qd[i] = s.eval(t, 1);
      qdd[i] = s.eval(t, 2);
    }
  }
  if (!derived_.empty()) applyDerived(t, q, qd, qdd);
}

}  // namespace sinew::engine
