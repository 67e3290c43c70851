// CoordinateCouplerConstraints with several independent coordinates
// (MultivariatePolynomialFunction), prescribed coordinates, and the motion's
// columns of dependent coordinates (issue 20): reader, kinematics (chain rule
// against finite differences), SO row folding (virtual work against finite
// differences), pipeline end to end, the Rajagopal walk's real coordinates.sto.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <sinew/engine/engine.hpp>
#include <sinew/engine/kinematics.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/engine/static_optimization.hpp>
#include <sinew/models/io.hpp>
#include <sinew/models/model.hpp>
#include <sinew/models/storage.hpp>

#include "fixtures.hpp"

namespace sm = sinew::models;
namespace se = sinew::engine;

namespace {

// dim 2, order 2, OpenSim's order (0,0) (0,1) (0,2) (1,0) (1,1) (2,0):
// f = 0.1 + 0.3 y - 0.2 y^2 + 0.5 x + 0.4 x y + 0.25 x^2.
sm::MultivariatePolynomialPtr wristPolynomial() {
  return std::make_shared<const sm::MultivariatePolynomial>(2, 2, std::vector<double>{0.1, 0.3, -0.2, 0.5, 0.4, 0.25});
}

// twoLinkArm plus a hand on a wrist pin whose q_wrist = f(q_shoulder, q_elbow).
sm::Model coupledArm() {
  sm::Model m = se::testing::twoLinkArm();
  m.bodies.push_back({"hand", 0.5, {0.0, -0.05, 0.0}, {0.002, 0.001, 0.002, 0, 0, 0}});
  sm::Joint wrist;
  wrist.name = "wrist";
  wrist.type = sm::JointType::Pin;
  wrist.parent_frame = {"lower_offset2", "lower", {0.0, -0.25, 0.0}, {0, 0, 0}};
  wrist.child_frame = {"hand_offset", "hand", {0, 0, 0}, {0, 0, 0}};
  wrist.axis = se::testing::unit(0.1, 0.0, 1.0);
  sm::Coordinate qw;
  qw.name = "q_wrist";
  qw.range_min = -1;
  qw.range_max = 1;
  wrist.coordinate = qw;
  m.joints.push_back(wrist);
  sm::CoordinateCoupler c;
  c.name = "wrist_con";
  c.dependent = "q_wrist";
  c.independent = "q_shoulder";
  c.independents = {"q_shoulder", "q_elbow"};
  c.multivariate = wristPolynomial();
  m.couplers.push_back(c);
  return m;
}

// A motion of q_shoulder, q_elbow (radians) and a q_wrist column of nonsense
// (up to 45 "rad", numbers that fit q_wrist's range as degrees, as the Rajagopal
// file's knee_angle_r_beta: the unit check would reject it).
sm::Storage coupledMotion() {
  sm::Storage s;
  s.name = "coupled";
  s.labels = {"q_shoulder", "q_elbow", "q_wrist"};
  for (int k = 0; k <= 100; ++k) {
    const double t = 0.01 * k;
    s.time.push_back(t);
    s.data.push_back({0.3 + 0.4 * std::sin(2 * t), 0.8 - 0.5 * std::cos(3 * t), 20 + 30 * std::sin(t)});
  }
  return s;
}

se::KinematicsOptions optionsFor(const se::Engine& e, const sm::Model& m) {
  se::KinematicsOptions k;
  k.lowpass_hz = std::nullopt;
  for (const auto& c : e.assembly().coordinates()) {
    k.default_values.push_back(c.default_value);
    k.ranges.emplace_back(c.range_min, c.range_max);
  }
  k.couplers = m.couplers;
  return k;
}

std::vector<bool> rotationalOf(const se::Engine& e) {
  std::vector<bool> r;
  for (const auto& c : e.assembly().coordinates()) r.push_back(c.rotational);
  return r;
}

}  // namespace

TEST(Couplers, MultivariatePolynomialOrderAndDerivatives) {
  // OpenSim's coefficient order: index 4 of dim 2 order 2 is x*y.
  const sm::MultivariatePolynomial xy(2, 2, {0, 0, 0, 0, 1, 0});
  EXPECT_DOUBLE_EQ(xy.value({3, 5}), 15);
  // dim 3 order 3 (20 coefficients): index 6 is y z^2 (MultivariatePolynomialFunction.h's table).
  std::vector<double> c6(20, 0.0);
  c6[6] = 1;
  EXPECT_DOUBLE_EQ(sm::MultivariatePolynomial(3, 3, c6).value({2, 3, 5}), 75);
  EXPECT_THROW(sm::MultivariatePolynomial(2, 2, {1, 2, 3}), std::invalid_argument);
  std::vector<double> c(20);
  for (size_t i = 0; i < c.size(); ++i) c[i] = std::sin(1.0 + 3.0 * double(i));
  const sm::MultivariatePolynomial p(3, 3, c);
  const std::vector<double> x{0.3, -0.7, 1.1};
  const double h = 1e-5;
  for (int i = 0; i < 3; ++i) {
    std::vector<double> a = x, b = x;
    a[size_t(i)] += h;
    b[size_t(i)] -= h;
    EXPECT_NEAR(p.partial(x, i), (p.value(a) - p.value(b)) / (2 * h), 1e-8) << "df/dx" << i;
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(p.partial2(x, i, j), (p.partial(a, j) - p.partial(b, j)) / (2 * h), 1e-7) << i << "," << j;
  }
  EXPECT_NEAR(p.scaled(2.5).value(x), 2.5 * p.value(x), 1e-12);
}

TEST(Couplers, ReaderTakesSeveralIndependentCoordinates) {
  auto osim = [](const std::string& names, const std::string& fn) {
    std::string bodies, joints;
    const char* q[3] = {"qa", "qb", "qc"};
    for (int i = 0; i < 3; ++i) {
      const std::string b = "b" + std::to_string(i), parent = i == 0 ? "/ground" : "/bodyset/b" + std::to_string(i - 1);
      bodies += "<Body name=\"" + b + "\"><mass>1</mass><mass_center>0 -0.1 0</mass_center><inertia>0.01 0.01 0.01 0 0 0</inertia></Body>";
      joints += "<PinJoint name=\"j" + std::to_string(i) + "\"><socket_parent_frame>p</socket_parent_frame><socket_child_frame>c</socket_child_frame>"
                "<coordinates><Coordinate name=\"" + q[i] + "\"/></coordinates><frames>"
                "<PhysicalOffsetFrame name=\"p\"><socket_parent>" + parent + "</socket_parent><translation>0 -0.2 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>"
                "<PhysicalOffsetFrame name=\"c\"><socket_parent>/bodyset/" + b + "</socket_parent><translation>0 0 0</translation><orientation>0 0 0</orientation></PhysicalOffsetFrame>"
                "</frames></PinJoint>";
    }
    return "<?xml version=\"1.0\"?><OpenSimDocument Version=\"40000\"><Model name=\"m\"><Ground name=\"ground\"/><gravity>0 -9.81 0</gravity>"
           "<BodySet><objects>" + bodies + "</objects></BodySet><JointSet><objects>" + joints + "</objects></JointSet>"
           "<ConstraintSet><objects><CoordinateCouplerConstraint name=\"con\"><isEnforced>true</isEnforced>"
           "<coupled_coordinates_function>" + fn + "</coupled_coordinates_function>"
           "<independent_coordinate_names>" + names + "</independent_coordinate_names>"
           "<dependent_coordinate_name>qc</dependent_coordinate_name><scale_factor>2</scale_factor>"
           "</CoordinateCouplerConstraint></objects></ConstraintSet></Model></OpenSimDocument>";
  };
  const std::string mvp = "<MultivariatePolynomialFunction><coefficients>0.1 0.3 -0.2 0.5 0.4 0.25</coefficients>"
                          "<dimension>2</dimension><order>2</order></MultivariatePolynomialFunction>";
  const sm::Model m = sm::readOsimString(osim("qa qb", mvp), "two.osim");
  ASSERT_EQ(m.couplers.size(), 1u);
  const sm::CoordinateCoupler& c = m.couplers[0];
  EXPECT_EQ(c.independentNames(), (std::vector<std::string>{"qa", "qb"}));
  ASSERT_TRUE(c.multivariate);
  EXPECT_NEAR(c.value({0.2, -0.4}), 2 * wristPolynomial()->value({0.2, -0.4}), 1e-14) << "scale_factor applied";
  // One-variable function with two independents; dimension mismatch; unknown coordinate.
  auto expectFails = [&](const std::string& xml, const std::string& what) {
    try {
      sm::readOsimString(xml, "bad.osim");
      ADD_FAILURE() << "expected an error containing '" << what << "'";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expectFails(osim("qa qb", "<LinearFunction><coefficients>1 0</coefficients></LinearFunction>"), "function of one variable");
  expectFails(osim("qa", mvp), "dimension 2 does not match");
  expectFails(osim("qa qz", mvp), "unknown coordinate 'qz'");
  expectFails(osim("qa qa", mvp), "listed twice");
}

TEST(Couplers, KinematicsFollowTheCouplerNotTheColumn) {
  const sm::Model m = coupledArm();
  const se::Engine e(m);
  const sm::Storage motion = coupledMotion();
  // Without the couplers the unit check rejects the nonsense column.
  se::KinematicsOptions plain = optionsFor(e, m);
  plain.couplers.clear();
  EXPECT_THROW(se::CoordinateTrajectories(motion, e.coordinateNames(), rotationalOf(e), false, plain),
               se::KinematicsError);
  const se::CoordinateTrajectories kin(motion, e.coordinateNames(), rotationalOf(e), false, optionsFor(e, m));
  ASSERT_EQ(kin.ignoredColumns(), std::vector<std::string>{"q_wrist"});
  EXPECT_EQ(kin.derivedCoordinates(), std::vector<std::string>{"q_wrist"});
  const int is = e.assembly().findCoordinate("q_shoulder"), ie = e.assembly().findCoordinate("q_elbow"),
            iw = e.assembly().findCoordinate("q_wrist");
  const auto f = wristPolynomial();
  Eigen::VectorXd q, qd, qdd, qa, qda, qdda, qb, qdb, qddb;
  const double h = 1e-4;
  for (double t : {0.2, 0.45, 0.8}) {
    kin.eval(t, q, qd, qdd);
    EXPECT_NEAR(q[iw], f->value({q[is], q[ie]}), 1e-14) << "q_wrist = f(q_shoulder, q_elbow)";
    kin.eval(t + h, qa, qda, qdda);
    kin.eval(t - h, qb, qdb, qddb);
    EXPECT_NEAR(qd[iw], (qa[iw] - qb[iw]) / (2 * h), 1e-6) << "chain rule q̇_d at t = " << t;
    EXPECT_NEAR(qdd[iw], (qda[iw] - qdb[iw]) / (2 * h), 1e-5) << "chain rule q̈_d at t = " << t;
  }
}

TEST(Couplers, FoldsAreTheVirtualWorkOnTheConstraintManifold) {
  const sm::Model m = coupledArm();
  se::Engine e(m);
  const int nc = e.numCoordinates();
  const int is = e.assembly().findCoordinate("q_shoulder"), ie = e.assembly().findCoordinate("q_elbow"),
            iw = e.assembly().findCoordinate("q_wrist");
  Eigen::VectorXd q(nc), qd(nc), qdd(nc), tau;
  q[is] = 0.4;
  q[ie] = 0.9;
  qd[is] = 0.7;
  qd[ie] = -0.3;
  qdd[is] = 1.2;
  qdd[ie] = 0.5;
  const auto f = wristPolynomial();
  q[iw] = f->value({q[is], q[ie]});
  qd[iw] = f->partial({q[is], q[ie]}, 0) * qd[is] + f->partial({q[is], q[ie]}, 1) * qd[ie];
  qdd[iw] = 0.3;
  e.setFrame(0, q, qd, false);
  e.calcInverseDynamics(qdd, tau);
  const std::vector<se::SOFrame::Fold> folds = se::couplerFolds(m, e.coordinateNames(), q);
  ASSERT_EQ(folds.size(), 2u);
  Eigen::VectorXd folded = tau;
  for (const auto& fo : folds) folded[fo.to] += fo.factor * folded[fo.from];
  // Virtual work of tau along the constrained displacement δq_i = h (δq_d = f(q + h e_i) − f(q)).
  const double h = 1e-6;
  for (int i : {is, ie}) {
    Eigen::VectorXd a = q, b = q;
    a[i] += h;
    b[i] -= h;
    const double dqd = (f->value({a[is], a[ie]}) - f->value({b[is], b[ie]})) / (2 * h);
    EXPECT_NEAR(folded[i], tau[i] + tau[iw] * dqd, 1e-7 * (1 + std::abs(tau[iw]))) << e.coordinateNames()[size_t(i)];
  }
  EXPECT_GT(std::abs(tau[iw]), 1e-3) << "the dependent row must carry a load for the test to mean something";
}

TEST(Couplers, PipelineRunsWithTheDependentColumnIgnored) {
  const sm::Model m = coupledArm();
  se::PipelineOptions opt;
  opt.lowpass_hz = std::nullopt;
  opt.reactions.clear();
  // Reserves: the hand's load folds into the shoulder and elbow rows.
  for (const char* c : {"q_shoulder", "q_elbow"}) {
    sm::CoordinateActuator a;
    a.name = std::string(c) + "_reserve";
    a.coordinate = c;
    a.optimal_force = 10;
    opt.reserves.push_back(a);
  }
  const se::PipelineResult r = se::runPipeline(m, coupledMotion(), false, opt);
  ASSERT_TRUE(r.so_ran);
  EXPECT_TRUE(r.so_failure_times.empty()) << (r.so_failure_messages.empty() ? "" : r.so_failure_messages[0]);
  int notices = 0;
  for (const auto& w : r.warnings)
    if (w.find("q_wrist") != std::string::npos && w.find("ignored") != std::string::npos) ++notices;
  EXPECT_EQ(notices, 1) << "one notice naming the ignored column";
  EXPECT_GE(r.inverse_dynamics.columnIndex("q_wrist_moment"), 0);
}

TEST(Couplers, PrescribedCoordinateFollowsItsFunctionOfTime) {
  sm::Model m = se::testing::twoLinkArm();
  const sm::FunctionPtr pf = sm::makePolynomial({0.3, -0.2, 0.6});  // 0.3 t^2 − 0.2 t + 0.6
  m.joints[1].coordinate->prescribed_function = pf;
  se::Engine e(m);
  sm::Storage s = coupledMotion();
  const se::KinematicsOptions base = optionsFor(e, m);
  se::KinematicsOptions k = base;
  k.prescribed.assign(size_t(e.numCoordinates()), nullptr);
  const int ie = e.assembly().findCoordinate("q_elbow");
  k.prescribed[size_t(ie)] = pf;
  const se::CoordinateTrajectories kin(s, e.coordinateNames(), rotationalOf(e), false, k);
  ASSERT_EQ(kin.ignoredColumns(), std::vector<std::string>{"q_elbow"});
  Eigen::VectorXd q, qd, qdd;
  kin.eval(0.5, q, qd, qdd);
  EXPECT_DOUBLE_EQ(q[ie], pf->value(0.5));
  EXPECT_DOUBLE_EQ(qd[ie], pf->derivative(0.5, 1));
  EXPECT_DOUBLE_EQ(qdd[ie], pf->derivative(0.5, 2));
  // Pipeline: SO has no equation for the prescribed coordinate (OpenSim's
  // isConstrained), its ID is still reported; one notice names the column.
  se::PipelineOptions opt;
  opt.lowpass_hz = std::nullopt;
  opt.reactions.clear();
  const se::PipelineResult r = se::runPipeline(m, s, false, opt);
  ASSERT_TRUE(r.so_ran);
  EXPECT_TRUE(r.so_failure_times.empty());
  EXPECT_GE(r.inverse_dynamics.columnIndex("q_elbow_moment"), 0);
  int notices = 0;
  for (const auto& w : r.warnings)
    if (w.find("q_elbow") != std::string::npos && w.find("ignored") != std::string::npos) ++notices;
  EXPECT_EQ(notices, 1);
}

TEST(Couplers, RajagopalRealCoordinatesFileRunsWithItsBetaColumns) {
  const std::string dir = std::string(SINEW_DATA_DIR) + "/gait/rajagopal-walk/";
  const sm::Model m = sm::readOsim(dir + "subject_walk_scaled.osim");
  ASSERT_FALSE(m.couplers.empty());
  const sm::Motion motion = sm::readMotion(dir + "coordinates.sto", std::nullopt);
  se::PipelineOptions opt;
  opt.start_time = 0.5;
  opt.end_time = 0.56;
  opt.run_static_optimization = false;
  opt.reactions.clear();
  const se::PipelineResult r = se::runPipeline(m, motion.table, motion.in_degrees, opt);
  EXPECT_GT(r.frames, 5);
  std::string notice;
  for (const auto& w : r.warnings)
    if (w.find("knee_angle_r_beta") != std::string::npos && w.find("ignored") != std::string::npos) notice = w;
  EXPECT_FALSE(notice.empty()) << "a notice names the ignored beta columns";
  EXPECT_NE(notice.find("knee_angle_l_beta"), std::string::npos) << notice;
  std::printf("notice: %s\n", notice.c_str());
}

// OpenSim's MomentArmSolver on an independent coordinate of a coupler: the moment
// arm along the constraint, -dL/dq_i with q_d = f(q_i) moving too.
TEST(Couplers, IndependentMomentArmIsTheDerivativeAlongTheConstraint) {
  sm::Model m = coupledArm();
  m.couplers[0].independents = {"q_elbow"};
  m.couplers[0].independent = "q_elbow";
  m.couplers[0].multivariate.reset();
  m.couplers[0].function = sm::makePolynomial({0.4, 0.6, -0.1});  // 0.4 q² + 0.6 q − 0.1
  sm::Muscle wm = m.muscles.back();
  wm.name = "wristflex";
  wm.path.resize(2);
  wm.path[0].body = "lower";
  wm.path[0].location = {0.02, -0.15, 0.0};
  wm.path[1].body = "hand";
  wm.path[1].location = {0.02, -0.03, 0.0};
  m.muscles.push_back(wm);
  se::PipelineOptions opt;
  opt.lowpass_hz = std::nullopt;
  opt.run_static_optimization = false;
  opt.reactions.clear();
  const sm::Storage motion = coupledMotion();
  const se::PipelineResult r = se::runPipeline(m, motion, false, opt);
  se::Engine e(m);
  const se::CoordinateTrajectories kin(motion, e.coordinateNames(), rotationalOf(e), false, optionsFor(e, m));
  const int ie = e.assembly().findCoordinate("q_elbow"), iw = e.assembly().findCoordinate("q_wrist");
  const sm::Storage& ma = r.moment_arms[size_t(ie)];
  const int col = ma.columnIndex("wristflex");
  ASSERT_GE(col, 0);
  const double h = 1e-6;
  double worst = 0, largest = 0;
  for (size_t k = 10; k < ma.rows(); k += 20) {
    Eigen::VectorXd q, qd, qdd;
    kin.eval(ma.time[k], q, qd, qdd);
    auto length = [&](double qe) {
      Eigen::VectorXd p = q;
      p[ie] = qe;
      p[iw] = m.couplers[0].function->value(qe);
      e.setFrame(ma.time[k], p, Eigen::VectorXd::Zero(q.size()), true);
      return e.muscleLengths()[e.numMuscles() - 1];
    };
    const double fd = -(length(q[ie] + h) - length(q[ie] - h)) / (2 * h);
    worst = std::max(worst, std::abs(ma.data[k][size_t(col)] - fd));
    largest = std::max(largest, std::abs(fd));
  }
  EXPECT_LT(worst, 1e-7) << "reported moment arm vs -dL/dq_elbow along the coupler";
  EXPECT_GT(largest, 1e-3);
}
