// arm26 static optimization against OpenSim's stored tutorial results
// (data/arm26/reference-opensim-tutorial/StaticOptimization/*Results): tutorial
// IK motion, canonical model, 6 Hz low-pass, exponent 2, no reserves. OpenSim's
// own test tolerances for Thelen2003 muscles: RMS activation <= 0.025 and RMS
// force <= 4 N per muscle. Also: the muscle-force helper against sinew::muscles.
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "sinew/engine/engine.hpp"
#include "sinew/engine/kinematics.hpp"
#include "sinew/engine/static_optimization.hpp"
#include "sinew/models/model.hpp"
#include "sinew/models/storage.hpp"

namespace se = sinew::engine;

namespace {

const std::string kDir = std::string(SINEW_DATA_DIR) + "/arm26/";

struct Arm26Frames {
  std::vector<std::string> coordinates;
  std::vector<double> times;
  std::vector<Eigen::VectorXd> tau, lengths, speeds;
  std::vector<Eigen::MatrixXd> R;
};

// Kinematics -> paths -> inverse dynamics for every OpenSim analysis frame.
const Arm26Frames& arm26Frames(const sinew::models::Model& model) {
  static const Arm26Frames frames = [&] {
    Arm26Frames f;
    se::Engine engine(model);
    f.coordinates = engine.coordinateNames();
    const auto mot = sinew::models::readStorage(kDir + "arm26_InverseKinematics_tutorial.mot");
    const se::CoordinateTrajectories kin(mot, f.coordinates, std::vector<bool>(f.coordinates.size(), true), true);
    Eigen::VectorXd q, qd, qdd, tau;
    for (double t : kin.sampleTimes()) {
      kin.eval(t, q, qd, qdd);
      engine.setFrame(t, q, qd);
      engine.calcInverseDynamics(qdd, tau);
      f.times.push_back(t);
      f.tau.push_back(tau);
      f.R.push_back(engine.momentArms());
      f.lengths.push_back(engine.muscleLengths());
      f.speeds.push_back(engine.muscleLengtheningSpeeds());
    }
    return f;
  }();
  return frames;
}

struct Comparison {
  std::vector<double> rms_activation, rms_force, max_activation;
  size_t rows = 0;
};

Comparison compare(const se::SOProblem& pb, const se::SOResult& res, const std::string& folder) {
  const auto ref_a = sinew::models::readStorage(kDir + "reference-opensim-tutorial/StaticOptimization/" + folder +
                                                "/arm26_StaticOptimization_activation.sto");
  const auto ref_f = sinew::models::readStorage(kDir + "reference-opensim-tutorial/StaticOptimization/" + folder +
                                                "/arm26_StaticOptimization_force.sto");
  Comparison c;
  const int nm = pb.numMuscles();
  c.rms_activation.assign(nm, 0);
  c.rms_force.assign(nm, 0);
  c.max_activation.assign(nm, 0);
  EXPECT_EQ(ref_a.rows(), res.frames.size());
  for (size_t k = 0; k < std::min(ref_a.rows(), res.frames.size()); ++k) {
    EXPECT_NEAR(ref_a.time[k], res.frames[k].time, 1e-6) << "frame " << k;
    for (int i = 0; i < nm; ++i) {
      const double da = res.frames[k].activation[i] - ref_a.data[k][ref_a.columnIndex(pb.muscle_names[i])];
      const double df = res.frames[k].force[i] - ref_f.data[k][ref_f.columnIndex(pb.muscle_names[i])];
      c.rms_activation[i] += da * da;
      c.rms_force[i] += df * df;
      c.max_activation[i] = std::max(c.max_activation[i], std::abs(da));
    }
    ++c.rows;
  }
  for (int i = 0; i < nm; ++i) {
    c.rms_activation[i] = std::sqrt(c.rms_activation[i] / c.rows);
    c.rms_force[i] = std::sqrt(c.rms_force[i] / c.rows);
  }
  return c;
}

se::SOResult solveArm26(const sinew::models::Model& model, se::SOCriterion criterion, double a_min,
                        se::SOProblem* problem_out) {
  const Arm26Frames& fr = arm26Frames(model);
  se::SOProblem pb = se::makeSOProblem(model, fr.coordinates, {});
  pb.a_min.setConstant(a_min);
  std::vector<sinew::muscles::ThelenParams> params;
  for (const auto& m : model.muscles) params.push_back(sinew::muscles::thelenParamsFrom(m.params));
  for (size_t k = 0; k < fr.times.size(); ++k) {
    se::SOFrame f;
    f.time = fr.times[k];
    f.tau = fr.tau[k];
    f.R = fr.R[k];
    se::setSOMuscleForces(params, pb.muscle_names, fr.lengths[k], fr.speeds[k], {criterion, false}, f);
    pb.frames.push_back(std::move(f));
  }
  se::SOResult res = se::solveStaticOptimization(pb);
  *problem_out = std::move(pb);
  return res;
}

void checkAgainstOpenSim(se::SOCriterion criterion, const std::string& folder) {
  const auto model = sinew::models::readOsim(kDir + "arm26.osim");
  se::SOProblem pb;
  // The stored results go below 0.01 (e.g. TRIlong 2e-5): OpenSim ran them with
  // min_control 0, so the comparison uses a_min = 0.
  const se::SOResult res = solveArm26(model, criterion, 0.0, &pb);
  ASSERT_TRUE(res.allOk()) << res.frames[res.failed_frames[0]].message;
  const Comparison c = compare(pb, res, folder);
  ASSERT_EQ(c.rows, 121u);
  for (int i = 0; i < pb.numMuscles(); ++i) {
    std::printf("%s %-8s RMS activation %.5f (max %.5f)  RMS force %.3f N\n", folder.c_str(),
                pb.muscle_names[i].c_str(), c.rms_activation[i], c.max_activation[i], c.rms_force[i]);
    EXPECT_LE(c.rms_activation[i], 0.025) << pb.muscle_names[i];
    EXPECT_LE(c.rms_force[i], 4.0) << pb.muscle_names[i];
  }
  std::printf("%s: %zu frames, %d Ipopt call(s), %d iterations, %.3f ms Ipopt, max violation %.2e\n",
              folder.c_str(), res.frames.size(), res.ipopt_calls, res.frames[0].iterations, 1e3 * res.ipopt_seconds, [&] {
                double v = 0;
                for (const auto& f : res.frames) v = std::max(v, f.constraint_violation);
                return v;
              }());
}

TEST(StaticOptimizationArm26, PhysiologicalMatchesOpenSimTutorial) {
  checkAgainstOpenSim(se::SOCriterion::Physiological, "PhysiologicalResults");
}

TEST(StaticOptimizationArm26, NonphysiologicalMatchesOpenSimTutorial) {
  checkAgainstOpenSim(se::SOCriterion::Nonphysiological, "NonphysiologicalResults");
}

TEST(StaticOptimizationArm26, MuscleForcesComeFromThelenRigidTendon) {
  const auto model = sinew::models::readOsim(kDir + "arm26.osim");
  const Arm26Frames& fr = arm26Frames(model);
  std::vector<sinew::muscles::ThelenParams> params;
  std::vector<std::string> names;
  for (const auto& m : model.muscles) {
    params.push_back(sinew::muscles::thelenParamsFrom(m.params));
    names.push_back(m.name);
  }
  const size_t k = fr.times.size() - 1;  // elbow flexed ~90°: fibres off optimum, passive > 0 somewhere
  se::SOFrame phys, nonphys, passive;
  se::setSOMuscleForces(params, names, fr.lengths[k], fr.speeds[k], {se::SOCriterion::Physiological, false}, phys);
  se::setSOMuscleForces(params, names, fr.lengths[k], fr.speeds[k], {se::SOCriterion::Nonphysiological, false},
                        nonphys);
  se::setSOMuscleForces(params, names, fr.lengths[k], fr.speeds[k], {se::SOCriterion::Physiological, true}, passive);
  for (size_t i = 0; i < params.size(); ++i) {
    const auto f = sinew::muscles::calcRigidTendonForces(params[i], fr.lengths[k][i], fr.speeds[k][i], true);
    EXPECT_DOUBLE_EQ(phys.f_active[i], f.active_per_activation) << names[i];
    EXPECT_DOUBLE_EQ(nonphys.f_active[i], params[i].max_isometric_force) << names[i];
    EXPECT_EQ(phys.f_passive[i], 0.0);
    EXPECT_DOUBLE_EQ(passive.f_passive[i], f.passive) << names[i];
    // Physiological capacity differs from F_iso (force-length-velocity matters).
    EXPECT_GT(std::abs(phys.f_active[i] - params[i].max_isometric_force), 1.0) << names[i];
  }
  Eigen::VectorXd bad = fr.lengths[k];
  bad[2] = std::nan("");
  try {
    se::setSOMuscleForces(params, names, bad, fr.speeds[k], {}, phys);
    FAIL() << "expected SOInputError";
  } catch (const se::SOInputError& e) {
    EXPECT_NE(std::string(e.what()).find("TRImed"), std::string::npos) << e.what();
  }
}

TEST(StaticOptimizationArm26, UnknownReserveCoordinateIsNamed) {
  const auto model = sinew::models::readOsim(kDir + "arm26.osim");
  sinew::models::CoordinateActuator a;
  a.name = "hip_reserve";
  a.coordinate = "hip_flexion";
  try {
    se::makeSOProblem(model, {"r_shoulder_elev", "r_elbow_flex"}, {a});
    FAIL() << "expected SOInputError";
  } catch (const se::SOInputError& e) {
    EXPECT_NE(std::string(e.what()).find("hip_flexion"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("hip_reserve"), std::string::npos) << e.what();
  }
  const auto reserves = sinew::models::readActuators(kDir + "arm26_Reserve_Actuators.xml", model);
  const se::SOProblem pb = se::makeSOProblem(model, {"r_shoulder_elev", "r_elbow_flex"}, reserves);
  ASSERT_EQ(pb.reserves.size(), 2u);
  EXPECT_EQ(pb.reserves[1].coordinate, 1);
  EXPECT_EQ(pb.a_min.size(), 6);
  EXPECT_DOUBLE_EQ(pb.a_min[0], 0.01);  // canonical model: min_control = minimum_activation
}

}  // namespace
