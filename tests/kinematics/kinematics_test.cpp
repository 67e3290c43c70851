// OpenSim-style motion preprocessing: padding, Butterworth, splines, pipeline.
#include "sinew/engine/kinematics.hpp"

#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../common/finite_difference.hpp"
#include "sinew/models/storage.hpp"

namespace e = sinew::engine;
using sinew::models::Storage;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> uniformTimes(int n, double dt, double t0 = 0.0) {
  std::vector<double> t(n);
  for (int i = 0; i < n; ++i) t[i] = t0 + i * dt;
  return t;
}

// Amplitude and phase of the f-Hz component of y(t) by least squares on [i0, i1).
std::complex<double> phasor(const std::vector<double>& t, const std::vector<double>& y, double f,
                            size_t i0, size_t i1) {
  // y ≈ A cos ωt + B sin ωt; normal equations
  double cc = 0, ss = 0, cs = 0, yc = 0, ys = 0;
  for (size_t i = i0; i < i1; ++i) {
    const double c = std::cos(2 * kPi * f * t[i]), s = std::sin(2 * kPi * f * t[i]);
    cc += c * c; ss += s * s; cs += c * s; yc += y[i] * c; ys += y[i] * s;
  }
  const double det = cc * ss - cs * cs;
  const double A = (yc * ss - ys * cs) / det, B = (ys * cc - yc * cs) / det;
  return {A, B};
}

Storage makeStorage(const std::vector<double>& t, const std::vector<std::string>& labels,
                    const std::vector<std::vector<double>>& cols) {
  Storage s;
  s.name = "synthetic";
  s.source_file = "synthetic.mot";
  s.labels = labels;
  s.time = t;
  s.data.assign(t.size(), std::vector<double>(cols.size()));
  for (size_t r = 0; r < t.size(); ++r)
    for (size_t c = 0; c < cols.size(); ++c) s.data[r][c] = cols[c][r];
  return s;
}

}  // namespace

// ------------------------------------------------------------------ padding
TEST(KinematicsPad, ReflectNegateKeepsValueAndSlope) {
  std::vector<double> x;
  for (int i = 0; i < 21; ++i) x.push_back(std::exp(0.1 * i) + 0.3 * std::sin(0.7 * i));
  const int pad = 10;
  const std::vector<double> s = e::padByReflection(x, pad);
  ASSERT_EQ(s.size(), x.size() + 2 * pad);
  for (size_t i = 0; i < x.size(); ++i) EXPECT_EQ(s[pad + i], x[i]);
  const size_t n = x.size(), a = pad, b = pad + n - 1;
  // point reflection about each end sample: s(a − k) − s(a) = −(s(a + k) − s(a))
  for (int k = 1; k <= pad; ++k) {
    EXPECT_NEAR(s[a - k] - s[a], -(s[a + k] - s[a]), 1e-14) << k;
    EXPECT_NEAR(s[b + k] - s[b], -(s[b - k] - s[b]), 1e-14) << k;
  }
  // hence the one-sided slopes across each junction are equal (value and slope continuous)
  EXPECT_NEAR(s[a] - s[a - 1], s[a + 1] - s[a], 1e-14);
  EXPECT_NEAR(s[b + 1] - s[b], s[b] - s[b - 1], 1e-14);
  // a uniform time column stays uniform
  const std::vector<double> t = e::padByReflection(uniformTimes(21, 0.01), pad);
  for (size_t i = 1; i < t.size(); ++i) EXPECT_NEAR(t[i] - t[i - 1], 0.01, 1e-15);
  EXPECT_NEAR(t.front(), -0.1, 1e-15);
  EXPECT_THROW(e::padByReflection(x, 21), e::KinematicsError);
  EXPECT_EQ(e::padByReflection(x, 0), x);
}

// --------------------------------------------------------------- Butterworth
TEST(KinematicsButterworth, SinglePassResponse) {
  const double dt = 1.0 / 120.0, fc = 6.0;
  const e::ButterworthCoefficients c = e::butterworth3Coefficients(dt, fc);
  auto H = [&](double f) {
    const std::complex<double> z1 = std::polar(1.0, -2 * kPi * f * dt);  // z⁻¹
    std::complex<double> num = 0, den = 0, zk = 1;
    for (int k = 0; k < 4; ++k, zk *= z1) {
      num += c.b[k] * zk;
      den += c.a[k] * zk;
    }
    return num / den;
  };
  EXPECT_NEAR(std::abs(H(0.0)), 1.0, 1e-14);                 // DC gain 1
  EXPECT_NEAR(std::abs(H(fc)), 1.0 / std::sqrt(2.0), 1e-14);  // −3 dB exactly at f_c (pre-warped)
  EXPECT_NEAR(std::abs(H(60.0)), 0.0, 1e-14);                 // zero at Nyquist (z = −1)
  // bilinear Butterworth magnitude: |H|² = 1 / (1 + (tan(πfT)/tan(πf_cT))⁶)
  for (double f : {1.0, 3.0, 9.0, 20.0, 45.0}) {
    const double r = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);
    EXPECT_NEAR(std::norm(H(f)), 1.0 / (1.0 + std::pow(r, 6)), 1e-13) << f;
  }
  // OpenSim lowers a cutoff at or above Nyquist to 0.49 f_s
  const e::ButterworthCoefficients c2 = e::butterworth3Coefficients(dt, 100.0);
  const e::ButterworthCoefficients c3 = e::butterworth3Coefficients(dt, 0.49 * 120.0);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(c2.b[k], c3.b[k]);
}

TEST(KinematicsButterworth, ForwardBackwardGainAndZeroPhase) {
  const double dt = 1.0 / 120.0, fc = 6.0;
  const int n = 2400;  // 20 s; measure away from the ends
  const std::vector<double> t = uniformTimes(n, dt);
  for (double f : {1.0, 6.0, 10.0}) {
    std::vector<double> x(n);
    for (int i = 0; i < n; ++i) x[i] = 2.0 + std::sin(2 * kPi * f * t[i] + 0.4);
    const std::vector<double> y = e::lowpassButterworth3(x, dt, fc);
    const std::complex<double> px = phasor(t, x, f, 600, 1800);
    const std::complex<double> py = phasor(t, y, f, 600, 1800);
    const double r = std::tan(kPi * f * dt) / std::tan(kPi * fc * dt);
    const double expected_gain = 1.0 / (1.0 + std::pow(r, 6));  // |H|², −6 dB at f_c
    EXPECT_NEAR(std::abs(py) / std::abs(px), expected_gain, 1e-9) << f << " Hz";  // got ~1e-14
    if (f == fc) {
      EXPECT_NEAR(std::abs(py) / std::abs(px), 0.5, 1e-9);
    }
    EXPECT_NEAR(std::arg(py / px), 0.0, 1e-9) << "phase lag at " << f << " Hz";  // got ~1e-15 rad
    // DC level passes unchanged
    double mean = 0;
    for (int i = 600; i < 1800; ++i) mean += y[i];
    EXPECT_NEAR(mean / 1200, 2.0, 1e-3);
  }
  // a constant passes exactly (first three samples are copied, the rest has unit DC gain)
  const std::vector<double> k = e::lowpassButterworth3(std::vector<double>(50, 3.25), dt, fc);
  for (double v : k) EXPECT_NEAR(v, 3.25, 1e-12);
  EXPECT_THROW(e::lowpassButterworth3({1, 2, 3}, dt, fc), e::KinematicsError);
}

// -------------------------------------------------------------------- spline
TEST(KinematicsSpline, InterpolatesAndDifferentiates) {
  // non-uniform abscissae, analytic signal y = sin(2π t) + t²
  std::vector<double> t, y;
  for (int i = 0; i <= 240; ++i) {
    const double ti = i / 240.0 + 0.0009 * std::sin(3.0 * i);
    t.push_back(ti);
    y.push_back(std::sin(2 * kPi * ti) + ti * ti);
  }
  const e::QuinticSpline s(t, y, "test");
  double max_interp = 0;
  for (size_t i = 0; i < t.size(); ++i) max_interp = std::max(max_interp, std::abs(s.eval(t[i]) - y[i]));
  EXPECT_LT(max_interp, 1e-13);  // got 4e-16
  // away from the natural end conditions the derivatives match the analytic ones
  double e0 = 0, e1 = 0, e2 = 0;
  for (double x = 0.2; x <= 0.8; x += 0.0013) {
    const double w = 2 * kPi;
    e0 = std::max(e0, std::abs(s.eval(x, 0) - (std::sin(w * x) + x * x)));
    e1 = std::max(e1, std::abs(s.eval(x, 1) - (w * std::cos(w * x) + 2 * x)));
    e2 = std::max(e2, std::abs(s.eval(x, 2) - (-w * w * std::sin(w * x) + 2)));
  }
  EXPECT_LT(e0, 1e-11);  // got 6.5e-13
  EXPECT_LT(e1, 3e-9);   // got 3.0e-10
  EXPECT_LT(e2, 3e-6);   // got 2.3e-7
  // derivative orders are consistent with each other (shared FD helper)
  for (double x : {0.13, 0.5, 0.77}) {
    EXPECT_TRUE(sinew::testing::checkDerivative([&](double u) { return s.eval(u, 0); }, x,
                                                s.eval(x, 1), 1e-5, 1e-7));
    EXPECT_TRUE(sinew::testing::checkDerivative([&](double u) { return s.eval(u, 1); }, x,
                                                s.eval(x, 2), 1e-5, 1e-6));
  }
  EXPECT_THROW(s.eval(1.5), e::KinematicsError);
  EXPECT_THROW(e::QuinticSpline({0, 1, 2, 3, 4}, {0, 1, 2, 3, 4}), e::KinematicsError);
  EXPECT_THROW(e::QuinticSpline({0, 1, 2, 2, 4, 5}, {0, 1, 2, 3, 4, 5}), e::KinematicsError);
}

// ------------------------------------------------------------------ pipeline
TEST(KinematicsPipeline, DegreesConvertedOnlyForRotationalColumns) {
  const std::vector<double> t = uniformTimes(40, 0.01);
  std::vector<double> ang(40), lin(40);
  for (int i = 0; i < 40; ++i) {
    ang[i] = 30.0 + 10.0 * t[i];
    lin[i] = 0.2 + 0.1 * t[i];
  }
  const Storage s = makeStorage(t, {"knee_angle", "pelvis_tx"}, {ang, lin});
  const e::CoordinateTrajectories k(s, {"pelvis_tx", "knee_angle"}, {false, true}, true,
                                    e::KinematicsOptions{std::nullopt});
  Eigen::VectorXd q, qd, qdd;
  k.eval(0.17, q, qd, qdd);
  EXPECT_NEAR(q[0], 0.2 + 0.1 * 0.17, 1e-12);
  EXPECT_NEAR(q[1], (30.0 + 10.0 * 0.17) * kPi / 180.0, 1e-12);
  EXPECT_NEAR(qd[1], 10.0 * kPi / 180.0, 1e-9);
  EXPECT_NEAR(qdd[0], 0.0, 1e-7);
  // radians in: no conversion
  const e::CoordinateTrajectories kr(s, {"knee_angle"}, {true}, false,
                                     e::KinematicsOptions{std::nullopt});
  kr.eval(0.17, q, qd, qdd);
  EXPECT_NEAR(q[0], 30.0 + 10.0 * 0.17, 1e-11);
  // no filter: the analysis frames are the raw rows
  EXPECT_EQ(k.sampleTimes(), t);
  EXPECT_FALSE(k.lowpassHz().has_value());
}

TEST(KinematicsPipeline, ColumnsThatAreNoCoordinateAreListedOnce) {
  // An extra .mot column (a marker) used to be ignored without a word.
  const std::vector<double> t = uniformTimes(20, 0.01);
  const std::vector<double> v(20, 0.3);
  const Storage s = makeStorage(t, {"knee_angle", "marker_tx", "/jointset/hip/hip_flexion/value",
                                    "/jointset/hip/hip_flexion/speed"}, {v, v, v, v});
  const e::CoordinateTrajectories k(s, {"knee_angle", "hip_flexion"}, {true, true}, false,
                                    e::KinematicsOptions{std::nullopt});
  EXPECT_EQ(k.unusedColumns(), std::vector<std::string>{"marker_tx"});  // value and speed columns are used
  const e::CoordinateTrajectories all(makeStorage(t, {"knee_angle"}, {v}), {"knee_angle"}, {true}, false,
                                      e::KinematicsOptions{std::nullopt});
  EXPECT_TRUE(all.unusedColumns().empty());
}

TEST(KinematicsPipeline, FilteredSlowSignalKeepsShapeAndDerivatives) {
  const double dt = 1.0 / 120.0;
  const std::vector<double> t = uniformTimes(121, dt);
  std::vector<double> y(121);
  const double w = 2 * kPi * 0.5;  // 0.5 Hz, far below the 6 Hz cutoff
  for (int i = 0; i < 121; ++i) y[i] = 40.0 * std::sin(w * t[i]) + 20.0;
  const Storage s = makeStorage(t, {"elbow"}, {y});
  const e::CoordinateTrajectories k(s, {"elbow"}, {true}, true, e::KinematicsOptions{6.0});
  ASSERT_TRUE(k.lowpassHz().has_value());
  // uniform input: padded by 60 rows each side, not resampled
  EXPECT_EQ(k.processedTimes().size(), 121u + 2 * 60);
  EXPECT_NEAR(k.processedTimes().front(), -0.5, 1e-14);
  const std::vector<double> frames = k.sampleTimes();
  ASSERT_EQ(frames.size(), 121u);
  EXPECT_EQ(frames.front(), 0.0);
  Eigen::VectorXd q, qd, qdd;
  double eq = 0, eqd = 0, eqdd = 0;
  const double d2r = kPi / 180.0;
  for (double tf : frames) {
    k.eval(tf, q, qd, qdd);
    eq = std::max(eq, std::abs(q[0] - (40.0 * std::sin(w * tf) + 20.0) * d2r));
    eqd = std::max(eqd, std::abs(qd[0] - 40.0 * w * std::cos(w * tf) * d2r));
    eqdd = std::max(eqdd, std::abs(qdd[0] + 40.0 * w * w * std::sin(w * tf) * d2r));
  }
  // reflection padding keeps the ends in shape; the rest is the filter's 1 − 1e-7 gain
  EXPECT_LT(eq, 1e-5);    // rad (amplitude 0.70 rad); got 1.8e-6
  EXPECT_LT(eqd, 5e-4);   // rad/s (amplitude 2.2 rad/s); got 9.6e-5
  EXPECT_LT(eqdd, 2e-2);  // rad/s² (amplitude 6.9 rad/s²); got 4.5e-3
  // OpenSim SO's accelerations (speed spline differentiated) agree with q̈
  double e_so = 0;
  Eigen::VectorXd qdd_so;
  for (double tf : frames) {
    k.eval(tf, q, qd, qdd);
    k.evalSpeedSplineAcceleration(tf, qdd_so);
    e_so = std::max(e_so, std::abs(qdd_so[0] - qdd[0]));
  }
  EXPECT_LT(e_so, 1e-6);   // rad/s² (amplitude 6.9); got 3.6e-8
  EXPECT_GT(e_so, 0.0);    // it is a different spline, not the same numbers
  EXPECT_THROW(k.evalSpeedSplineAcceleration(2.0, qdd_so), e::KinematicsError);
  EXPECT_THROW(k.eval(2.0, q, qd, qdd), e::KinematicsError);
  EXPECT_THROW(k.sampleTimes(2.0, 3.0), e::KinematicsError);
  EXPECT_EQ(k.sampleTimes(0.25, 0.75).size(), 61u);
}

TEST(KinematicsPipeline, NonUniformTimeIsResampledAtSmallestStep) {
  std::vector<double> t(60), y(60);
  for (int i = 0; i < 60; ++i) {
    t[i] = i * 0.01 + ((i % 3 == 1) ? 2e-6 : 0.0);  // smallest step 0.01 − 2e-6
    y[i] = std::cos(3.0 * t[i]);
  }
  const Storage s = makeStorage(t, {"q"}, {y});
  const e::CoordinateTrajectories k(s, {"q"}, {false}, false, e::KinematicsOptions{6.0});
  const std::vector<double>& pt = k.processedTimes();
  const double dt_min = 0.01 - 2e-6;
  for (size_t i = 1; i < pt.size(); ++i) ASSERT_NEAR(pt[i] - pt[i - 1], dt_min, 1e-12);
  // the padded range starts at 2 t_0 − t_30 and the grid does not overshoot its end
  EXPECT_NEAR(pt.front(), -t[30], 1e-15);
  EXPECT_LE(pt.back(), 2 * t[59] - t[29] + 1e-15);
  // the analysis frames start at the last sample at or before t_0
  EXPECT_LE(k.sampleTimes().front(), 0.0);
  EXPECT_GT(k.sampleTimes().front(), -dt_min);
}

TEST(KinematicsPipeline, BadInputNamesFileAndColumn) {
  const std::vector<double> t = uniformTimes(10, 0.01);
  const Storage s = makeStorage(t, {"a"}, {std::vector<double>(10, 1.0)});
  try {
    e::CoordinateTrajectories k(s, {"r_elbow_flex"}, {true}, true);
    FAIL() << "expected KinematicsError";
  } catch (const e::KinematicsError& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("synthetic.mot"), std::string::npos) << m;
    EXPECT_NE(m.find("r_elbow_flex"), std::string::npos) << m;
  }
  const Storage few = makeStorage(uniformTimes(5, 0.01), {"a"}, {std::vector<double>(5, 1.0)});
  EXPECT_THROW(e::CoordinateTrajectories(few, {"a"}, {true}, true), e::KinematicsError);
  EXPECT_THROW(e::CoordinateTrajectories(s, {"a"}, {true}, true, e::KinematicsOptions{-1.0}),
               e::KinematicsError);
}

// ------------------------------------------------------------ arm26 motions
// OpenSim's filtered inverse-dynamics result for the tutorial motion has its
// frames at the padded/resampled/filtered sample times (−2e-7 … 0.9999994 s).
TEST(KinematicsArm26, TutorialMotionFramesMatchOpenSim) {
  const Storage mot =
      sinew::models::readStorage(std::string(SINEW_DATA_DIR) + "/arm26/arm26_InverseKinematics_tutorial.mot");
  const Storage ref = sinew::models::readStorage(
      std::string(SINEW_DATA_DIR) +
      "/arm26/reference-opensim-tutorial/InverseDynamics/FilteredResults/arm26_InverseDynamics.sto");
  const e::CoordinateTrajectories k(mot, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, true,
                                    e::KinematicsOptions{6.0});
  const std::vector<double> frames = k.sampleTimes();
  ASSERT_EQ(frames.size(), ref.time.size());
  for (size_t i = 0; i < frames.size(); ++i)
    ASSERT_NEAR(frames[i], ref.time[i], 1e-12) << "frame " << i;  // got 5e-15
  EXPECT_LT(frames.front(), 0.0);
  // filtered q stays within a fraction of a degree of the raw IK angles
  Eigen::VectorXd q, qd, qdd;
  double worst = 0;
  for (size_t r = 0; r < mot.time.size(); ++r) {
    k.eval(mot.time[r], q, qd, qdd);
    worst = std::max(worst, std::abs(q[1] - mot.data[r][1] * kPi / 180.0));
  }
  EXPECT_LT(worst, 0.1 * kPi / 180.0);  // got 0.033°
  // the unfiltered result's frames are the raw rows
  const Storage ref_raw = sinew::models::readStorage(
      std::string(SINEW_DATA_DIR) +
      "/arm26/reference-opensim-tutorial/InverseDynamics/UnfilteredResults/arm26_InverseDynamics.sto");
  const e::CoordinateTrajectories kr(mot, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, true,
                                     e::KinematicsOptions{std::nullopt});
  const std::vector<double> raw_frames = kr.sampleTimes();
  ASSERT_EQ(raw_frames.size(), ref_raw.time.size());
  for (size_t i = 0; i < raw_frames.size(); ++i) EXPECT_NEAR(raw_frames[i], ref_raw.time[i], 6e-9);
}

TEST(KinematicsArm26, OpenSimCoreMotionInDegrees) {
  const Storage mot =
      sinew::models::readStorage(std::string(SINEW_DATA_DIR) + "/arm26/arm26_InverseKinematics.mot");
  const e::CoordinateTrajectories k(mot, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, true);
  const std::vector<double> frames = k.sampleTimes();
  EXPECT_EQ(frames.size(), 121u);
  EXPECT_NEAR(frames.front(), -2e-7, 5e-8);  // docs/arm26_model.md §12 item 2: shifted time stamps
  Eigen::VectorXd q, qd, qdd;
  k.eval(frames.back(), q, qd, qdd);
  EXPECT_NEAR(q[1], 90.11 * kPi / 180.0, 0.5 * kPi / 180.0);  // elbow ends near 90°
  for (double tf : frames) {
    k.eval(tf, q, qd, qdd);
    ASSERT_TRUE(q.allFinite() && qd.allFinite() && qdd.allFinite());
  }
}

// ------------------------------------------- OpenSim 4 state-path columns
// Coordinates found by state path (/jointset/<joint>/<coord>/value, as
// OpenSim's formCompleteStorages / findStateLabelIndex), speeds from
// /jointset/<joint>/<coord>/speed used as q̇ (AnalyzeTool with a states file).
namespace {
// arm26 states table: shoulder q = sin, its speed column = 2·cos (deliberately
// not dq/dt, so a test can tell which one is used); elbow has no speed column.
Storage arm26StatesTable(int n, double dt) {
  const std::vector<double> t = uniformTimes(n, dt);
  std::vector<double> sh(n), el(n), sh_u(n), act(n, 0.05);
  for (int i = 0; i < n; ++i) {
    sh[i] = std::sin(t[i]);
    sh_u[i] = 2.0 * std::cos(t[i]);
    el[i] = 0.5 + 0.25 * t[i] * t[i];
  }
  return makeStorage(t,
                     {"/forceset/BIClong/activation", "/jointset/r_shoulder/r_shoulder_elev/value",
                      "/jointset/r_elbow/r_elbow_flex/value", "/jointset/r_shoulder/r_shoulder_elev/speed",
                      "/forceset/BIClong/fiber_length"},
                     {act, sh, el, sh_u, act});
}
}  // namespace

TEST(KinematicsStatePaths, ValueColumnsByStatePathAndSpeedColumnsUsed) {
  const Storage s = arm26StatesTable(40, 0.01);
  const e::CoordinateTrajectories k(s, {"r_shoulder_elev", "r_elbow_flex"}, {true, true}, false,
                                    e::KinematicsOptions{std::nullopt});
  EXPECT_TRUE(k.speedFromMotion(0));
  EXPECT_FALSE(k.speedFromMotion(1));
  Eigen::VectorXd q, qd, qdd, qdd_so;
  for (size_t r = 0; r < s.rows(); ++r) {
    const double t = s.time[r];
    k.eval(t, q, qd, qdd);
    EXPECT_NEAR(q[0], std::sin(t), 1e-12);
    EXPECT_NEAR(q[1], 0.5 + 0.25 * t * t, 1e-12);
    EXPECT_NEAR(qd[0], 2.0 * std::cos(t), 1e-12);  // the speed column, not d(sin)/dt
    EXPECT_NEAR(qd[1], 0.5 * t, 1e-9);              // differentiated
    EXPECT_NEAR(qdd[1], 0.5, 1e-6);
    k.evalSpeedSplineAcceleration(t, qdd_so);
    EXPECT_DOUBLE_EQ(qdd_so[0], qdd[0]);  // q̈ is the speed spline's derivative
  }
  k.eval(0.205, q, qd, qdd);
  EXPECT_NEAR(qdd[0], -2.0 * std::sin(0.205), 1e-7);
  // opting out differentiates q as before
  e::KinematicsOptions no_u{std::nullopt};
  no_u.use_speed_columns = false;
  const e::CoordinateTrajectories kq(s, {"r_shoulder_elev"}, {true}, false, no_u);
  EXPECT_FALSE(kq.speedFromMotion(0));
  kq.eval(0.2, q, qd, qdd);
  EXPECT_NEAR(qd[0], std::cos(0.2), 1e-9);
}

TEST(KinematicsStatePaths, SpeedColumnsInDegreesAndUnusedWhenFiltered) {
  // a slow states table in degrees: q = 40 sin(ωt), u = 40 ω cos(ωt) [deg/s]
  const double dt = 1.0 / 100.0, w = 2 * kPi * 0.5;
  const int n = 101;
  const std::vector<double> t = uniformTimes(n, dt);
  std::vector<double> q_deg(n), u_deg(n);
  for (int i = 0; i < n; ++i) {
    q_deg[i] = 40.0 * std::sin(w * t[i]);
    u_deg[i] = 40.0 * w * std::cos(w * t[i]);
  }
  const Storage s = makeStorage(t, {"/jointset/elbow/elbow_flex/value", "/jointset/elbow/elbow_flex/speed"},
                                {q_deg, u_deg});
  const double d2r = kPi / 180.0;
  Eigen::VectorXd q, qd, qdd;
  // unfiltered: the speed column, converted like its angle
  const e::CoordinateTrajectories k(s, {"elbow_flex"}, {true}, true, e::KinematicsOptions{std::nullopt});
  ASSERT_TRUE(k.speedFromMotion(0));
  for (size_t r = 0; r < s.rows(); ++r) {
    k.eval(t[r], q, qd, qdd);
    EXPECT_NEAR(q[0], q_deg[r] * d2r, 1e-12);
    EXPECT_NEAR(qd[0], u_deg[r] * d2r, 1e-12);
  }
  // filtered (OpenSim's coordinates_file path): q filtered and differentiated
  const e::CoordinateTrajectories kf(s, {"elbow_flex"}, {true}, true, e::KinematicsOptions{6.0});
  EXPECT_FALSE(kf.speedFromMotion(0));
  double eqd = 0;
  for (double tf : kf.sampleTimes()) {
    kf.eval(tf, q, qd, qdd);
    eqd = std::max(eqd, std::abs(qd[0] - 40.0 * w * std::cos(w * tf) * d2r));
  }
  EXPECT_LT(eqd, 5e-4);  // rad/s, as KinematicsPipeline.FilteredSlowSignalKeepsShapeAndDerivatives
}

TEST(KinematicsStatePaths, PlainNameFirstShortTailsAndAmbiguity) {
  const std::vector<double> t = uniformTimes(10, 0.01);
  const std::vector<double> one(10, 1.0), two(10, 2.0), three(10, 3.0);
  Eigen::VectorXd q, qd, qdd;
  // plain name wins over a state path (formCompleteStorages tries the name first)
  const Storage both = makeStorage(t, {"/jointset/j/c/value", "c"}, {one, two});
  e::CoordinateTrajectories(both, {"c"}, {false}, false, e::KinematicsOptions{std::nullopt}).eval(0.02, q, qd, qdd);
  EXPECT_DOUBLE_EQ(q[0], 2.0);
  // shorter tails of the path (OpenSim 4.0 betas): j/c/value, c/value
  for (const char* label : {"j/c/value", "c/value"}) {
    const Storage s = makeStorage(t, {label}, {three});
    e::CoordinateTrajectories(s, {"c"}, {false}, false, e::KinematicsOptions{std::nullopt}).eval(0.02, q, qd, qdd);
    EXPECT_DOUBLE_EQ(q[0], 3.0) << label;
  }
  // not a path element boundary: "/jointset/j/xc/value" is not coordinate c
  const Storage other = makeStorage(t, {"/jointset/j/xc/value"}, {one});
  EXPECT_THROW(e::CoordinateTrajectories(other, {"c"}, {false}, false), e::KinematicsError);
  // two paths for one coordinate: an error naming both
  const Storage twice = makeStorage(t, {"/jointset/j/c/value", "/jointset/k/c/value"}, {one, two});
  try {
    e::CoordinateTrajectories k(twice, {"c"}, {false}, false);
    FAIL() << "expected KinematicsError";
  } catch (const e::KinematicsError& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("/jointset/j/c/value"), std::string::npos) << m;
    EXPECT_NE(m.find("/jointset/k/c/value"), std::string::npos) << m;
  }
  // the missing-column message shows both accepted forms
  try {
    e::CoordinateTrajectories k(other, {"r_elbow_flex"}, {true}, false);
    FAIL() << "expected KinematicsError";
  } catch (const e::KinematicsError& ex) {
    const std::string m = ex.what();
    EXPECT_NE(m.find("/jointset/<joint>/r_elbow_flex/value"), std::string::npos) << m;
    EXPECT_NE(m.find("synthetic.mot"), std::string::npos) << m;
  }
}

// The shipped OpenSim 4.5 file: every coordinate found by its state path.
TEST(KinematicsStatePaths, MocoWalkingCoordinatesByStatePath) {
  const Storage mot =
      sinew::models::readStorage(std::string(SINEW_DATA_DIR) + "/gait/rajagopal-walk/coordinates.sto");
  const std::vector<std::string> coords = {"pelvis_tilt", "pelvis_ty", "hip_flexion_r", "knee_angle_r",
                                           "ankle_angle_l", "lumbar_extension", "elbow_flex_r"};
  const std::vector<bool> rot = {true, false, true, true, true, true, true};
  const e::CoordinateTrajectories k(mot, coords, rot, false, e::KinematicsOptions{6.0});
  for (int i = 0; i < k.size(); ++i) EXPECT_FALSE(k.speedFromMotion(i));  // a coordinates file: no speeds
  const std::vector<double> frames = k.sampleTimes();
  EXPECT_NEAR(static_cast<double>(frames.size()), 1350.0, 2.0);  // 1 ms steps, padded, maybe resampled
  EXPECT_NEAR(frames.front(), 0.45, 1e-3);
  Eigen::VectorXd q, qd, qdd;
  k.eval(mot.time[0], q, qd, qdd);
  EXPECT_NEAR(q[1], 0.96796985, 2e-3);  // pelvis_ty [m], filtered
  for (double tf : k.sampleTimes()) {
    k.eval(tf, q, qd, qdd);
    ASSERT_TRUE(q.allFinite() && qd.allFinite() && qdd.allFinite());
  }
}
