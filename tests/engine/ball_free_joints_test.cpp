// OpenSim BallJoint / FreeJoint (Simbody Ball / Free with Euler angles, as
// OpenSim sets them): q are body-fixed X-Y-Z angles, u the angular velocity in
// the parent offset frame. Checked against an equivalent model whose joints are
// a CustomJoint of identity axes (Free) and a GimbalJoint (Ball), where u = q̇:
// same poses and body velocities, u from q̇ and u̇ from q̈ against finite
// differences, ID forces tau_ball = N^T tau_custom (q̇ = N u), moment arms
// likewise, and joint reactions (with reserves on a Custom knee, the Ball hip
// and the Free pelvis) that balance every body (Newton-Euler).
#include <sinew/engine/engine.hpp>
#include <sinew/engine/errors.hpp>
#include <sinew/engine/joint_reactions.hpp>
#include <sinew/engine/pipeline.hpp>
#include <sinew/models/errors.hpp>
#include <sinew/models/model.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

using namespace sinew;
using namespace sinew::engine;

namespace {

std::string coord(const std::string& name, const char* motion = nullptr) {
  std::string m = motion ? std::string("<motion_type>") + motion + "</motion_type>" : "";
  return "<Coordinate name=\"" + name + "\">" + m + "<default_value>0</default_value></Coordinate>";
}

std::string frames(const std::string& pname, const std::string& pbody, const std::string& ptr,
                   const std::string& por, const std::string& cname, const std::string& cbody,
                   const std::string& ctr, const std::string& cor) {
  auto f = [](const std::string& n, const std::string& b, const std::string& t, const std::string& o) {
    return "<PhysicalOffsetFrame name=\"" + n + "\"><socket_parent>" + b + "</socket_parent><translation>" + t +
           "</translation><orientation>" + o + "</orientation></PhysicalOffsetFrame>";
  };
  return "<socket_parent_frame>" + pname + "</socket_parent_frame><socket_child_frame>" + cname +
         "</socket_child_frame><frames>" + f(pname, pbody, ptr, por) + f(cname, cbody, ctr, cor) + "</frames>";
}

std::string axis(const std::string& slot, const std::string& c, const std::string& ax, const std::string& coefs) {
  return "<TransformAxis name=\"" + slot + "\"><function><LinearFunction><coefficients>" + coefs +
         "</coefficients></LinearFunction></function><coordinates>" + c + "</coordinates><axis>" + ax +
         "</axis></TransformAxis>";
}

const char* kPelvisRot[3] = {"pelvis_rx", "pelvis_ry", "pelvis_rz"};
const char* kPelvisTr[3] = {"pelvis_tx", "pelvis_ty", "pelvis_tz"};
const char* kHip[3] = {"hip_rx", "hip_ry", "hip_rz"};
const char* kXYZ[3] = {"1 0 0", "0 1 0", "0 0 1"};

// pelvis (Free or its CustomJoint) -> thigh (Ball or Gimbal) -> shank (Custom
// knee: rotation about z with a coupled translation along x), one muscle.
std::string model(bool ball_free) {
  const std::string fr_pelvis = frames("ground_offset", "/ground", "0.1 0.9 -0.05", "0.2 -0.1 0.3", "pelvis_offset",
                                       "/bodyset/pelvis", "0.01 -0.02 0.03", "-0.1 0.05 0.2");
  const std::string fr_hip = frames("pelvis_hip", "/bodyset/pelvis", "-0.07 -0.06 0.08", "0.1 0.2 -0.3", "thigh_hip",
                                    "/bodyset/thigh", "0 0.17 0", "0.05 0 0.1");
  std::string pelvis_coords, hip_coords;
  for (int k = 0; k < 3; ++k) pelvis_coords += coord(kPelvisRot[k], "rotational");
  for (int k = 0; k < 3; ++k) pelvis_coords += coord(kPelvisTr[k], "translational");
  for (int k = 0; k < 3; ++k) hip_coords += coord(kHip[k]);
  std::string pelvis, hip;
  if (ball_free) {
    pelvis = "<FreeJoint name=\"ground_pelvis\">" + fr_pelvis + "<coordinates>" + pelvis_coords +
             "</coordinates></FreeJoint>";
    hip = "<BallJoint name=\"hip\">" + fr_hip + "<coordinates>" + hip_coords + "</coordinates></BallJoint>";
  } else {
    std::string st;
    for (int k = 0; k < 3; ++k) st += axis("rotation" + std::to_string(k + 1), kPelvisRot[k], kXYZ[k], "1 0");
    for (int k = 0; k < 3; ++k) st += axis("translation" + std::to_string(k + 1), kPelvisTr[k], kXYZ[k], "1 0");
    pelvis = "<CustomJoint name=\"ground_pelvis\">" + fr_pelvis + "<coordinates>" + pelvis_coords +
             "</coordinates><SpatialTransform>" + st + "</SpatialTransform></CustomJoint>";
    hip = "<GimbalJoint name=\"hip\">" + fr_hip + "<coordinates>" + hip_coords + "</coordinates></GimbalJoint>";
  }
  const std::string fr_knee = frames("thigh_knee", "/bodyset/thigh", "0.01 -0.2 0.005", "0 0.1 0", "shank_knee",
                                     "/bodyset/shank", "0 0.2 0", "0 0 0");
  const std::string knee = "<CustomJoint name=\"knee\">" + fr_knee + "<coordinates>" + coord("knee") +
                           "</coordinates><SpatialTransform>" + axis("rotation1", "knee", "0 0 1", "1 0") +
                           axis("translation1", "knee", "1 0 0", "0.02 0.001") + "</SpatialTransform></CustomJoint>";
  auto body = [](const std::string& n, const char* mass, const char* com, const char* inertia) {
    return "<Body name=\"" + n + "\"><mass>" + mass + "</mass><mass_center>" + com + "</mass_center><inertia>" +
           inertia + "</inertia></Body>";
  };
  auto point = [](const std::string& n, const std::string& b, const std::string& p) {
    return "<PathPoint name=\"" + n + "\"><socket_parent_frame>/bodyset/" + b +
           "</socket_parent_frame><location>" + p + "</location></PathPoint>";
  };
  return R"(<?xml version="1.0" encoding="UTF-8"?><OpenSimDocument Version="40000"><Model name="ball_free">)"
         "<Ground name=\"ground\"/><gravity>0 -9.80665 0</gravity><BodySet><objects>" +
         body("pelvis", "11.0", "-0.07 0.01 0.02", "0.10 0.09 0.05 0.004 -0.002 0.003") +
         body("thigh", "8.8", "0.005 -0.17 0.01", "0.11 0.03 0.12 -0.005 0.002 0.004") +
         body("shank", "3.5", "-0.01 -0.19 0.0", "0.05 0.005 0.05 0.001 0.0005 -0.002") +
         "</objects></BodySet><JointSet><objects>" + pelvis + hip + knee +
         "</objects></JointSet><ForceSet><objects><Thelen2003Muscle name=\"vas\"><GeometryPath name=\"path\">"
         "<PathPointSet><objects>" +
         point("p1", "pelvis", "0.03 -0.05 0.09") + point("p2", "thigh", "0.04 -0.2 0.02") +
         point("p3", "shank", "0.05 0.15 0.01") +
         "</objects></PathPointSet></GeometryPath><max_isometric_force>1000</max_isometric_force>"
         "<optimal_fiber_length>0.1</optimal_fiber_length><tendon_slack_length>0.2</tendon_slack_length>"
         "</Thelen2003Muscle></objects></ForceSet></Model></OpenSimDocument>";
}

struct Pair {
  models::Model mb = models::readOsimString(model(true), "<ball_free>");
  models::Model mc = models::readOsimString(model(false), "<custom_equivalent>");
  Engine b{mb}, c{mc};
};

Eigen::VectorXd sample(int n, double scale, double phase) {
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v[i] = scale * std::sin(1.7 * i + phase) + 0.1 * scale * std::cos(0.3 * i);
  return v;
}

// q̇ = N u for the model's Ball / Free rotations (block diagonal, 1 elsewhere), in
// coordinate order: pelvis rx ry rz tx ty tz, hip rx ry rz, knee.
Eigen::MatrixXd kinematicN(const Eigen::VectorXd& q) {
  Eigen::MatrixXd N = Eigen::MatrixXd::Identity(q.size(), q.size());
  for (int first : {0, 6}) {
    const SimTK::Mat33 Nb = SimTK::Rotation::calcNForBodyXYZInParentFrame(SimTK::Vec3(q[first], q[first + 1], q[first + 2]));
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) N(first + i, first + j) = Nb(i, j);
  }
  return N;
}

const int kN = 10;
const Eigen::VectorXd kQ = (Eigen::VectorXd(kN) << 0.3, -0.4, 0.25, 0.1, 0.95, -0.2, 0.5, -0.35, 0.6, -0.9).finished();

}  // namespace

TEST(BallFreeJoints, ReadAsOpenSimDefinesThem) {
  const Pair p;
  ASSERT_EQ(p.mb.joints.size(), 3u);
  EXPECT_EQ(p.mb.joints[0].type, models::JointType::Free);
  EXPECT_EQ(p.mb.joints[1].type, models::JointType::Ball);
  ASSERT_EQ(p.mb.joints[0].coordinates.size(), 6u);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(p.mb.joints[0].coordinates[size_t(k)].rotational, k < 3);
  for (const auto& c : p.mb.joints[1].coordinates) EXPECT_TRUE(c.rotational);
  EXPECT_EQ(p.b.coordinateNames(), p.c.coordinateNames());
  EXPECT_FALSE(p.b.assembly().qdotIsU());
  EXPECT_TRUE(p.c.assembly().qdotIsU());
}

TEST(BallFreeJoints, BadCoordinatesNameTheJoint) {
  std::string two = model(true);
  two.replace(two.find(coord("hip_rz")), coord("hip_rz").size(), "");
  try {
    models::readOsimString(two, "<two>");
    FAIL() << "a BallJoint with 2 coordinates was accepted";
  } catch (const models::ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("BallJoint expects 3 coordinates"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("<two>"), std::string::npos) << e.what();
  }
  std::string wrong = model(true);
  wrong.replace(wrong.find(coord("pelvis_tx", "translational")), coord("pelvis_tx", "translational").size(),
                coord("pelvis_tx", "rotational"));
  EXPECT_THROW(models::readOsimString(wrong, "<wrong>"), models::ParseError);
}

TEST(BallFreeJoints, SamePosesAndVelocitiesAsTheEquivalentCustomJoints) {
  Pair p;
  const Eigen::VectorXd qd = sample(kN, 1.3, 0.4);
  p.b.setFrame(0, kQ, qd);
  p.c.setFrame(0, kQ, qd);
  double speed = 0;
  for (int i = 1; i < p.b.matter().getNumBodies(); ++i) {
    const SimTK::MobilizedBodyIndex m(i);
    const auto& bb = p.b.matter().getMobilizedBody(m);
    const auto& bc = p.c.matter().getMobilizedBody(m);
    EXPECT_LT((bb.getBodyOriginLocation(p.b.state()) - bc.getBodyOriginLocation(p.c.state())).norm(), 1e-12) << i;
    EXPECT_LT((bb.getBodyRotation(p.b.state()).asMat33() - bc.getBodyRotation(p.c.state()).asMat33()).norm(), 1e-12);
    const SimTK::SpatialVec vb = bb.getBodyVelocity(p.b.state()), vc = bc.getBodyVelocity(p.c.state());
    EXPECT_LT((vb[0] - vc[0]).norm() + (vb[1] - vc[1]).norm(), 1e-12) << "body " << i;
    speed = std::max(speed, vb[0].norm());
  }
  EXPECT_GT(speed, 1.0);
  // The Ball's speeds are not q̇ (else the test above could not tell them apart).
  const auto& hip = p.b.assembly().coordinates()[6];
  EXPECT_GT(std::abs(p.b.state().getU()[hip.u_index] - qd[6]), 1e-2);
}

TEST(BallFreeJoints, SpeedsAndTheirRatesMatchFiniteDifferences) {
  // Along q(t) = q0 + q̇0 t + q̈ t²/2: the Ball's u against the finite difference
  // of R_FM (w_FM in F), and u̇ (forward dynamics under the ID forces) against
  // the finite difference of u.
  Pair p;
  const Eigen::VectorXd qd0 = sample(kN, 1.1, 0.9), qdd = sample(kN, 3.0, 2.1);
  auto qAt = [&](double t) { Eigen::VectorXd q = kQ + qd0 * t + 0.5 * qdd * t * t; return q; };
  auto qdAt = [&](double t) { Eigen::VectorXd v = qd0 + qdd * t; return v; };
  const double h = 1e-5;
  const SimTK::MobilizedBodyIndex hip_body = p.b.matter().getMobilizedBody(SimTK::MobilizedBodyIndex(2)).getMobilizedBodyIndex();
  auto R_FM = [&](double t) {
    p.b.setFrame(t, qAt(t), qdAt(t));
    return p.b.matter().getMobilizedBody(hip_body).getMobilizerTransform(p.b.state()).R();
  };
  auto uAt = [&](double t) {
    p.b.setFrame(t, qAt(t), qdAt(t));
    Eigen::VectorXd u(p.b.state().getNU());
    for (int i = 0; i < u.size(); ++i) u[i] = p.b.state().getU()[i];
    return u;
  };
  const SimTK::Mat33 dR = (R_FM(h).asMat33() - R_FM(-h).asMat33()) / (2 * h);
  const SimTK::Mat33 W = dR * ~R_FM(0).asMat33();  // [w_FM]x in F
  const SimTK::Vec3 w_fd((W(2, 1) - W(1, 2)) / 2, (W(0, 2) - W(2, 0)) / 2, (W(1, 0) - W(0, 1)) / 2);
  const Eigen::VectorXd u0 = uAt(0);
  const auto& mb = p.b.matter().getMobilizedBody(hip_body);
  const int u_hip = mb.getFirstUIndex(p.b.state());
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(u0[u_hip + k], w_fd[k], 1e-8) << "hip u" << k;
  EXPECT_GT(w_fd.norm(), 0.5);

  const Eigen::VectorXd udot_fd = (uAt(h) - uAt(-h)) / (2 * h);
  p.b.setFrame(0, qAt(0), qdAt(0));
  Eigen::VectorXd tau, qdd_back;
  p.b.calcInverseDynamics(qdd, tau);
  p.b.setMobilityForces(tau);
  p.b.calcForwardAccelerations(qdd_back);
  for (int j = 0; j < kN; ++j) EXPECT_NEAR(qdd_back[j], qdd[j], 1e-8) << p.b.coordinateNames()[size_t(j)];
  for (int i = 0; i < udot_fd.size(); ++i) EXPECT_NEAR(p.b.state().getUDot()[i], udot_fd[i], 1e-6) << "u" << i;
  EXPECT_GT(udot_fd.norm(), 1.0);
}

TEST(BallFreeJoints, InverseDynamicsPerMobilityIsNTransposeOfTheCustomJoints) {
  // OpenSim's InverseDynamicsTool reports each coordinate's mobility force (the
  // residual per u). Power: tau_b . u = tau_c . q̇ = tau_c . N u, so tau_b = N^T tau_c.
  Pair p;
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = kQ + sample(kN, 0.3, trial);
    const Eigen::VectorXd qd = trial == 0 ? Eigen::VectorXd::Zero(kN) : sample(kN, 1.5, 1.0 + trial);
    const Eigen::VectorXd qdd = trial == 0 ? Eigen::VectorXd::Zero(kN) : sample(kN, 4.0, 2.0 + trial);
    Eigen::VectorXd tb, tc;
    p.b.setFrame(0, q, qd);
    p.b.calcInverseDynamics(qdd, tb);
    p.c.setFrame(0, q, qd);
    p.c.calcInverseDynamics(qdd, tc);
    const Eigen::VectorXd expected = kinematicN(q).transpose() * tc;
    for (int j = 0; j < kN; ++j)
      EXPECT_NEAR(tb[j], expected[j], 1e-9 * (1 + tc.norm())) << p.b.coordinateNames()[size_t(j)] << " trial " << trial;
    EXPECT_GT((tb - tc).cwiseAbs().maxCoeff(), 1e-3) << "N != 1 must show";
    EXPECT_GT(tc.norm(), 10.0);
  }
}

TEST(BallFreeJoints, MomentArmsPerMobilityAreNTransposeOfTheCustomJoints) {
  Pair p;
  p.b.setFrame(0, kQ, Eigen::VectorXd::Zero(kN));
  p.c.setFrame(0, kQ, Eigen::VectorXd::Zero(kN));
  const Eigen::MatrixXd expected = kinematicN(kQ).transpose() * p.c.momentArms();
  EXPECT_LT((p.b.momentArms() - expected).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_GT(p.c.momentArms().col(0).segment(6, 3).norm(), 1e-2);
  // The custom model's moment arm is -dL/dq (finite difference of the length).
  for (int j = 6; j < 9; ++j) {
    const double h = 1e-6;
    Eigen::VectorXd qp = kQ, qm = kQ;
    qp[j] += h;
    qm[j] -= h;
    p.c.setFrame(0, qp, Eigen::VectorXd::Zero(kN));
    const double Lp = p.c.muscleLengths()[0];
    p.c.setFrame(0, qm, Eigen::VectorXd::Zero(kN));
    const double Lm = p.c.muscleLengths()[0];
    p.c.setFrame(0, kQ, Eigen::VectorXd::Zero(kN));
    EXPECT_NEAR(p.c.momentArms()(j, 0), -(Lp - Lm) / (2 * h), 1e-8) << j;
  }
}

TEST(BallFreeJoints, ReactionsWithReservesBalanceEveryBody) {
  // Reserves on every coordinate (Free pelvis, Ball hip, Custom knee). The
  // reported reaction excludes their load: a moment R_GF tau about the Ball's F
  // axes, moment + force for the Free joint (whose reaction is then zero), and a
  // pure moment tau about the Custom knee's rotation axis (its translation
  // coupled to the angle takes none). With those added back, every body obeys
  // Newton-Euler.
  Pair p;
  Engine& e = p.b;
  const Eigen::VectorXd qd = sample(kN, 1.2, 0.3);
  Eigen::VectorXd tau = sample(kN, 20.0, 1.1), T(1);
  T << 400;
  e.setFrame(0, kQ, qd);
  e.setMuscleTensions(T);
  e.setMobilityForces(tau);
  const auto reactions = resolveReactions(e, {{"all", ReactionBody::Child, ReactionFrame::Ground}});
  ASSERT_EQ(reactions.size(), 3u);
  Eigen::VectorXd out;
  calcJointReactions(e, reactions, out);
  const SimTK::State& s = e.state();
  const auto& matter = e.matter();
  auto v3 = [&](int at) { return SimTK::Vec3(out[at], out[at + 1], out[at + 2]); };
  // Expected reserve loads on each child at Mo, in G.
  const auto& joints = e.assembly().joints();
  std::vector<SimTK::SpatialVec> reserve(3);
  for (int j = 0; j < 3; ++j) {
    const JointInfo& J = joints[size_t(j)];
    const SimTK::Rotation R_GF = matter.getMobilizedBody(J.parent_mobod).getBodyRotation(s) * J.X_PF.R();
    const SimTK::Vec3 m = j == 2 ? SimTK::Vec3(0) : R_GF * SimTK::Vec3(tau[J.coordinate], tau[J.coordinate + 1], tau[J.coordinate + 2]);
    const SimTK::Vec3 f = j == 0 ? R_GF * SimTK::Vec3(tau[3], tau[4], tau[5]) : SimTK::Vec3(0);
    reserve[size_t(j)] = j == 2 ? SimTK::SpatialVec(tau[9] * (R_GF * SimTK::Vec3(0, 0, 1)), SimTK::Vec3(0))
                                : SimTK::SpatialVec(m, f);
  }
  EXPECT_LT(v3(0).norm() + v3(3).norm(), 1e-9) << "a Free joint transmits no constraint load";
  const auto& applied = e.system().getRigidBodyForces(s, SimTK::Stage::Dynamics);  // gravity + muscle
  double worst = 0, scale = 0;
  for (int b = 1; b <= 3; ++b) {
    const SimTK::MobilizedBodyIndex mbx(b);
    const auto& mb = matter.getMobilizedBody(mbx);
    const models::Body& body = *p.mb.findBody(e.assembly().bodyName(mbx));
    const SimTK::Vec3 c_G = mb.findStationLocationInGround(s, toVec3(body.com));
    SimTK::Vec3 f = applied[mbx][1];
    SimTK::Vec3 m = applied[mbx][0] - (c_G - mb.getBodyOriginLocation(s)) % applied[mbx][1];
    for (int j = 0; j < 3; ++j) {
      const JointInfo& J = joints[size_t(j)];
      const double sign = J.mobod == mbx ? 1 : (J.parent_mobod == mbx ? -1 : 0);
      if (sign == 0) continue;
      const SimTK::Vec3 fr = v3(9 * j) + reserve[size_t(j)][1], pr = v3(9 * j + 6);
      f += sign * fr;
      m += sign * (v3(9 * j + 3) + reserve[size_t(j)][0] + (pr - c_G) % fr);
    }
    const SimTK::Vec3 a_c = mb.findStationAccelerationInGround(s, toVec3(body.com));
    const SimTK::Vec3 w = mb.getBodyAngularVelocity(s), alpha = mb.getBodyAngularAcceleration(s);
    const auto& I = body.inertia;
    const SimTK::Mat33 Ic_B(I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2]);
    const SimTK::Mat33 R = mb.getBodyRotation(s).asMat33();
    const SimTK::Mat33 Ic_G = R * Ic_B * ~R;
    worst = std::max({worst, (body.mass * a_c - f).norm(), (Ic_G * alpha + w % (Ic_G * w) - m).norm()});
    scale = std::max({scale, f.norm(), m.norm()});
  }
  EXPECT_GT(scale, 10.0);
  EXPECT_LT(worst, 1e-9) << "scale " << scale;
  // The knee's reported reaction does no work along its motion (H^T F = 0):
  // H = (z; 0.02 x) of the knee's F frame, in G.
  const JointInfo& K = joints[2];
  const SimTK::Rotation R_GF = matter.getMobilizedBody(K.parent_mobod).getBodyRotation(s) * K.X_PF.R();
  const double power = ~(R_GF * SimTK::Vec3(0, 0, 1)) * v3(18 + 3) + 0.02 * (~(R_GF * SimTK::Vec3(1, 0, 0)) * v3(18));
  EXPECT_LT(std::abs(power), 1e-9);
  EXPECT_GT(v3(18).norm(), 10.0);
}

TEST(BallFreeJoints, CouplersAndMovingPointsOnBallRotationsAreRejected) {
  models::Model m = models::readOsimString(model(true), "<ball_free>");
  models::CoordinateCoupler cp;
  cp.name = "hip_couple";
  cp.dependent = "knee";
  cp.independent = "hip_rx";
  m.couplers.push_back(cp);
  try {
    Engine e(m);
    FAIL() << "a coupler on a Ball rotation was accepted";
  } catch (const ModelError& err) {
    EXPECT_NE(std::string(err.what()).find("hip_couple"), std::string::npos) << err.what();
  }
}

TEST(BallFreeJoints, SinewIdPipelineReportsTheMobilityForcesWithOpenSimsLabels) {
  // ID, SO (a reserve on every coordinate) and reactions through runPipeline, as
  // `sinew id` runs them: the ID columns are <coord>_moment / _force, and at each
  // frame (the motion's samples, no filter) tau_ball = N^T tau_custom.
  const Pair p;
  models::Storage motion;
  motion.name = "ball_free_motion";
  motion.labels = p.b.coordinateNames();
  for (int k = 0; k <= 40; ++k) {
    const double t = 0.01 * k;
    motion.time.push_back(t);
    std::vector<double> row(kN);
    for (int j = 0; j < kN; ++j) row[size_t(j)] = kQ[j] + 0.4 * std::sin(3.0 * t + 0.7 * j) * (j >= 3 && j < 6 ? 0.2 : 1.0);
    motion.data.push_back(row);
  }
  PipelineOptions opt;
  opt.lowpass_hz = std::nullopt;
  for (const std::string& c : motion.labels) opt.reserves.push_back({c + "_reserve", c, 100.0});
  const PipelineResult rb = runPipeline(p.mb, motion, false, opt);
  const PipelineResult rc = runPipeline(p.mc, motion, false, opt);
  ASSERT_EQ(rb.inverse_dynamics.labels, rc.inverse_dynamics.labels);
  EXPECT_EQ(rb.inverse_dynamics.labels[0], "pelvis_rx_moment");
  EXPECT_EQ(rb.inverse_dynamics.labels[3], "pelvis_tx_force");
  EXPECT_EQ(rb.inverse_dynamics.labels[6], "hip_rx_moment");
  ASSERT_EQ(rb.inverse_dynamics.rows(), motion.rows());
  double worst = 0, differs = 0;
  for (size_t k = 0; k < motion.rows(); ++k) {
    ASSERT_NEAR(rb.inverse_dynamics.time[k], motion.time[k], 1e-12);
    const Eigen::VectorXd q = Eigen::Map<const Eigen::VectorXd>(motion.data[k].data(), kN);
    const Eigen::VectorXd tb = Eigen::Map<const Eigen::VectorXd>(rb.inverse_dynamics.data[k].data(), kN);
    const Eigen::VectorXd tc = Eigen::Map<const Eigen::VectorXd>(rc.inverse_dynamics.data[k].data(), kN);
    worst = std::max(worst, (tb - kinematicN(q).transpose() * tc).cwiseAbs().maxCoeff() / (1 + tc.norm()));
    differs = std::max(differs, (tb - tc).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(differs, 1e-2);
  EXPECT_TRUE(rb.so_ran);
  EXPECT_TRUE(rb.so_failure_times.empty());
  ASSERT_EQ(rb.reactions.rows(), motion.rows());
  for (const auto& row : rb.reactions.data)
    for (double v : row) ASSERT_TRUE(std::isfinite(v));
}

TEST(BallFreeJoints, StatesFileSpeedsAreNotTakenAsRates) {
  // A states file's /speed columns of Ball / Free rotations are OpenSim's u, not
  // q̇: the pipeline differentiates the coordinates instead (same ID as without them).
  const Pair p;
  models::Storage plain, states;
  for (const std::string& c : p.b.coordinateNames()) {
    const std::string joint = c.rfind("pelvis", 0) == 0 ? "ground_pelvis" : (c == "knee" ? "knee" : "hip");
    plain.labels.push_back(c);
    states.labels.push_back("/jointset/" + joint + "/" + c + "/value");
  }
  for (const std::string& c : p.b.coordinateNames()) {
    const std::string joint = c.rfind("pelvis", 0) == 0 ? "ground_pelvis" : (c == "knee" ? "knee" : "hip");
    states.labels.push_back("/jointset/" + joint + "/" + c + "/speed");
  }
  for (int k = 0; k <= 20; ++k) {
    const double t = 0.01 * k;
    std::vector<double> row(kN);
    for (int j = 0; j < kN; ++j) row[size_t(j)] = kQ[j] + 0.3 * std::sin(2.0 * t + 0.5 * j);
    plain.time.push_back(t);
    plain.data.push_back(row);
    states.time.push_back(t);
    row.resize(2 * kN, 50.0);  // speeds no rate of these coordinates has
    states.data.push_back(row);
  }
  PipelineOptions opt;
  opt.lowpass_hz = std::nullopt;
  opt.run_static_optimization = false;
  const PipelineResult a = runPipeline(p.mb, plain, false, opt), b = runPipeline(p.mb, states, false, opt);
  ASSERT_EQ(a.inverse_dynamics.rows(), b.inverse_dynamics.rows());
  for (size_t k = 0; k < a.inverse_dynamics.rows(); ++k)
    for (size_t j = 0; j < a.inverse_dynamics.labels.size(); ++j)
      EXPECT_NEAR(a.inverse_dynamics.data[k][j], b.inverse_dynamics.data[k][j], 1e-9) << a.inverse_dynamics.labels[j];
}

TEST(BallFreeJoints, ForwardAccelerationsConserveEnergy) {
  // RK4 on (q, q̇) with q̈ from calcForwardAccelerations (gravity only): the
  // energy of the falling, tumbling Free/Ball/knee chain is conserved, which it
  // is not unless q̈ = N u̇ + Ṅ u and u = N^-1 q̇ are both right.
  Pair p;
  Engine& e = p.b;
  const double dt = 1e-3;
  Eigen::VectorXd q = kQ, v = sample(kN, 0.8, 0.2), a;
  auto energy = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    e.setFrame(0, qq, vv, false);
    return e.system().calcKineticEnergy(e.state()) + e.system().calcPotentialEnergy(e.state());
  };
  auto acc = [&](const Eigen::VectorXd& qq, const Eigen::VectorXd& vv) {
    e.setFrame(0, qq, vv, false);
    e.calcForwardAccelerations(a);
    return a;
  };
  const double E0 = energy(q, v);
  double ke_max = 0;
  for (int step = 0; step < 300; ++step) {
    const Eigen::VectorXd a1 = acc(q, v);
    const Eigen::VectorXd q2 = q + 0.5 * dt * v, v2 = v + 0.5 * dt * a1;
    const Eigen::VectorXd a2 = acc(q2, v2);
    const Eigen::VectorXd q3 = q + 0.5 * dt * v2, v3 = v + 0.5 * dt * a2;
    const Eigen::VectorXd a3 = acc(q3, v3);
    const Eigen::VectorXd q4 = q + dt * v3, v4 = v + dt * a3;
    const Eigen::VectorXd a4 = acc(q4, v4);
    q += dt / 6 * (v + 2 * v2 + 2 * v3 + v4);
    v += dt / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    e.setFrame(0, q, v, false);
    ke_max = std::max(ke_max, e.system().calcKineticEnergy(e.state()));
  }
  EXPECT_GT(ke_max, 10.0) << "the chain moves";
  EXPECT_LT(std::abs(energy(q, v) - E0), 1e-7 * ke_max);
}
