// Calibration end to end on arm26 (targets from the engine), the calibrated .osim
// in the engine, and bad input.
#include <gtest/gtest.h>

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/osim_edit.hpp>
#include <sinew/calibration/osim_output.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>

#include <cmath>
#include <filesystem>
#include <unistd.h>

namespace cal = sinew::calibration;

namespace {

const std::string kArm26 = SINEW_DATA_DIR "/arm26/arm26.osim";

struct Data {
  sinew::models::Model model = sinew::models::readOsim(kArm26);
  cal::Chain chain{model};
  std::vector<Eigen::VectorXd> qs;
  Eigen::MatrixXd R;  // engine moment arms, (n * nc) x nm
  Data(int n, double phase) {
    sinew::engine::Engine e(model);
    R.resize(n * 2, e.numMuscles());
    for (int i = 0; i < n; ++i) {
      Eigen::VectorXd q(2);
      q << -0.3 + 1.4 * std::fmod(0.618 * i + phase, 1.0), 0.1 + 2.0 * std::fmod(0.414 * i + phase, 1.0);
      qs.push_back(q);
      e.setFrame(0, q, Eigen::VectorXd::Zero(2));
      R.middleRows(2 * i, 2) = e.momentArms();
    }
  }
  cal::MuscleProblem problem(const cal::MusclePath& path, int muscle) const {
    cal::MuscleProblem p;
    p.path = &path;
    p.chain = &chain;
    p.target_mm.resize(static_cast<Eigen::Index>(qs.size()), static_cast<Eigen::Index>(path.coordinates.size()));
    for (size_t i = 0; i < qs.size(); ++i) {
      p.poses.push_back(chain.calcPose(qs[i]));
      for (size_t k = 0; k < path.coordinates.size(); ++k)
        p.target_mm(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(k)) =
            1e3 * R(static_cast<Eigen::Index>(2 * i) + path.coordinates[k], muscle);
    }
    return p;
  }
};

int muscleIndex(const sinew::models::Model& m, const std::string& name) {
  for (size_t i = 0; i < m.muscles.size(); ++i)
    if (m.muscles[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(Calibrate, RecoversTricepsLateralisFromEngineTargets) {
  const Data train(30, 0.0), held(10, 0.37);
  const int mi = muscleIndex(train.model, "TRIlat");
  const cal::MusclePath path = cal::buildMusclePath(train.model, train.chain, "TRIlat", cal::StructureKind::Original);
  ASSERT_EQ(path.dim, 12);
  const cal::MuscleProblem prob = train.problem(path, mi);
  cal::MultiStartOptions opt;
  opt.starts = 84;
  opt.jobs = 2;
  opt.threshold = 1e-4;
  const auto r = cal::calibrateMultiStart(prob, opt);
  EXPECT_LT(r.normalized_cost, 1e-4);
  // Validation with the non-smooth method on held-out configurations (Eq. 17).
  const cal::MuscleProblem vp = held.problem(path, mi);
  const auto v = cal::validate(vp, r.best.p);
  EXPECT_LT(v.mean_abs_mm.maxCoeff(), 0.1);
  // Bounds held: origin/insertion within 30 mm of the model values.
  for (int i = 0; i < path.dim; ++i) {
    EXPECT_GE(r.best.p[i], path.lower[i] - 1e-9) << path.param_names[i];
    EXPECT_LE(r.best.p[i], path.upper[i] + 1e-9) << path.param_names[i];
  }
}

namespace {

// The model's own path parameters of BRA and TRIlat (cylinder axes oriented for
// the obstacle set) written as per-muscle cylinders: the engine must give the
// obstacle-set moment arms back. one_sided: the cylinders are written as
// writtenCylinders chooses (quadrant x, frame turned by gamma) and the engine
// runs OpenSim's one-sided rule; otherwise quadrant "all" and the default engine.
void checkWrittenModelInEngine(bool one_sided) {
  const Data held(8, 0.21);
  const auto tmp = std::filesystem::temp_directory_path() / ("sinew_calib_" + std::to_string(::getpid()) + ".osim");
  std::vector<cal::MusclePath> paths;
  paths.reserve(2);
  std::vector<cal::CalibratedMuscle> out;
  std::vector<Eigen::MatrixXd> model_r;
  cal::Smoothing hard;
  hard.smooth = false;
  for (const char* m : {"BRA", "TRIlat"}) {
    paths.push_back(cal::buildMusclePath(held.model, held.chain, m, cal::StructureKind::Original));
    const cal::MuscleProblem prob = held.problem(paths.back(), muscleIndex(held.model, m));
    Eigen::VectorXd p = paths.back().p_reference, flipped = p;
    const int i = paths.back().cylinders.at(0).param;
    flipped[i + 4] += M_PI;
    flipped[i + 5] = -flipped[i + 5];
    if (cal::costJ(prob, flipped, hard) < cal::costJ(prob, p, hard)) p = flipped;
    std::vector<cal::WrittenCylinder> written;
    if (one_sided) {
      written = cal::writtenCylinders(prob, p);
      for (const auto& w : written) {
        EXPECT_GT(w.wraps, 0) << m;
        EXPECT_EQ(w.quadrant_agrees, w.configurations) << m << ": OpenSim's rule disagrees with the obstacle set";
      }
    }
    out.push_back({&paths.back(), p, written});
    model_r.push_back(cal::evalMomentArmsMm(prob, p, hard));
  }
  cal::writeCalibratedOsim(kArm26, out, held.chain.bodyNames(), tmp.string());
  const sinew::models::Model cm = sinew::models::readOsim(tmp.string());
  std::filesystem::remove(tmp);
  ASSERT_NE(cm.findWrapObject("TRI_BRA"), nullptr);  // per-muscle cylinder
  sinew::engine::EngineOptions eo;
  eo.one_sided_cylinders = one_sided;
  sinew::engine::Engine e(cm, eo);
  for (size_t k = 0; k < 2; ++k) {
    const int mi = muscleIndex(cm, paths[k].muscle);
    for (size_t i = 0; i < held.qs.size(); ++i) {
      e.setFrame(0, held.qs[i], Eigen::VectorXd::Zero(2));
      const double r_engine = 1e3 * e.momentArms()(1, mi);
      EXPECT_NEAR(r_engine, model_r[k](static_cast<Eigen::Index>(i), 0), 1e-3) << paths[k].muscle << " config " << i;
    }
  }
}

}  // namespace

TEST(OsimOutput, CalibratedModelGivesTheCalibratedMomentArmsInTheEngine) { checkWrittenModelInEngine(false); }

TEST(OsimOutput, OneSidedCalibratedModelGivesTheCalibratedMomentArmsInTheEngine) {
  checkWrittenModelInEngine(true);
}

TEST(OsimOutput, IdleWrapObjectLeavesTheWrittenPath) {
  // TRIlong with TRIlonghh idle (--idle-obstacles drop): the calibrated path was
  // fitted without it, so the written path must not wrap over it; the wrap object
  // itself, and the calibrated cylinders' PathWraps, stay.
  const sinew::models::Model model = sinew::models::readOsim(kArm26);
  const cal::Chain chain(model);
  const cal::MusclePath path =
      cal::buildMusclePath(model, chain, "TRIlong", cal::StructureKind::Original, {}, {"TRIlonghh"});
  ASSERT_EQ(path.idle_wrap_objects, std::vector<std::string>{"TRIlonghh"});
  const auto tmp = std::filesystem::temp_directory_path() / ("sinew_idle_" + std::to_string(::getpid()) + ".osim");
  cal::writeCalibratedOsim(kArm26, {{&path, path.p_reference, {}}}, chain.bodyNames(), tmp.string());
  const sinew::models::Model cm = sinew::models::readOsim(tmp.string());
  std::filesystem::remove(tmp);
  const int mi = muscleIndex(cm, "TRIlong");
  ASSERT_GE(mi, 0);
  int calibrated = 0;
  for (const auto& w : cm.muscles[static_cast<size_t>(mi)].wraps) {
    EXPECT_NE(w.wrap_object, "TRIlonghh");
    calibrated += w.wrap_object.find("_TRIlong") != std::string::npos ? 1 : 0;
  }
  EXPECT_EQ(calibrated, static_cast<int>(path.cylinders.size()));
  EXPECT_NE(cm.findWrapObject("TRIlonghh"), nullptr);
}

TEST(Calibrate, BadInputNamesTheMuscle) {
  const sinew::models::Model m = sinew::models::readOsim(kArm26);
  const cal::Chain chain(m);
  try {
    cal::buildMusclePath(m, chain, "NOPE", cal::StructureKind::Original);
    FAIL() << "no exception";
  } catch (const cal::CalibrationError& e) {
    EXPECT_NE(std::string(e.what()).find("NOPE"), std::string::npos) << e.what();
  }
  EXPECT_THROW(cal::parseStructureKind("triple"), cal::CalibrationError);
}

TEST(Calibrate, MultiStartCombinesSeparableBlocks) {
  // TRIlong without its idle ellipsoid: shoulder and elbow are separate blocks. The
  // multi-start's result is never worse than any single start and says which start
  // each block came from.
  const Data train(20, 0.0);
  const int mi = muscleIndex(train.model, "TRIlong");
  const cal::MusclePath path =
      cal::buildMusclePath(train.model, train.chain, "TRIlong", cal::StructureKind::Original, {}, {"TRIlonghh"});
  ASSERT_EQ(cal::separableBlocks(path, train.chain).size(), 2u);
  const cal::MuscleProblem prob = train.problem(path, mi);
  cal::MultiStartOptions opt;
  opt.starts = 8;
  opt.jobs = 2;
  opt.threshold = 1e-12;  // run every start
  opt.final_max_iterations = 50;
  opt.polish_gain_factors.clear();
  const auto r = cal::calibrateMultiStart(prob, opt);
  ASSERT_EQ(r.block_starts.size(), 2u);
  cal::Smoothing hard;
  hard.smooth = false;
  EXPECT_NEAR(cal::costJ(prob, r.best.p, hard), r.best.cost_nonsmooth, 1e-9 * (1 + r.best.cost_nonsmooth));
  for (int s = 0; s < opt.starts; ++s) {
    const auto one = cal::solveFrom(prob, cal::randomInitialPoint(path, train.chain, opt.seed, s), opt.solve);
    EXPECT_LE(r.best.cost_nonsmooth, one.cost_nonsmooth * (1 + 1e-12)) << "start " << s;
  }
  for (int s : r.block_starts) EXPECT_TRUE(s >= -1 && s < opt.starts) << s;
}

TEST(OsimOutput, SelectNamedMatchesNamesWithQuotes) {
  // Names go in as an XPath variable, not pasted into the expression: quotes and
  // brackets in a wrap object's name still match, and only that element.
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string("<Model><BodySet><objects><Body name=\"it's\"/><Body name='a\"b]'/>"
                              "<Body name=\"plain\"/></objects></BodySet></Model>"));
  const pugi::xml_node model = doc.child("Model");
  for (const char* n : {"it's", "a\"b]", "plain"}) {
    const pugi::xml_node b = cal::selectNamed(model, "BodySet/objects/Body[@name=$name]", n);
    ASSERT_TRUE(b) << n;
    EXPECT_STREQ(b.attribute("name").value(), n);
  }
  EXPECT_FALSE(cal::selectNamed(model, "BodySet/objects/Body[@name=$name]", "' or '1'='1"));
}

TEST(Calibrate, StallStopEndsStageThreeOnUnfittableTargets) {
  // BICshort (straight) with +-5 mm of target noise: no start gets J/(N m) below
  // 100k = 1 mm^2, every start lands on the same optimum. The paper's rule runs all
  // the starts; the stall stop ends stage 3 after stall_batches flat batches.
  const Data train(16, 0.0);
  const int mi = muscleIndex(train.model, "BICshort");
  const cal::MusclePath path = cal::buildMusclePath(train.model, train.chain, "BICshort", cal::StructureKind::Original);
  cal::MuscleProblem prob = train.problem(path, mi);
  for (Eigen::Index i = 0; i < prob.target_mm.size(); ++i) prob.target_mm(i) += 5.0 * std::sin(12.9898 * double(i + 1));
  cal::MultiStartOptions opt;
  opt.starts = 140;
  opt.jobs = 2;
  opt.polish_gain_factors.clear();
  opt.stall_batches = 0;
  const auto paper = cal::calibrateMultiStart(prob, opt);
  EXPECT_GE(paper.normalized_cost, 1.0);
  EXPECT_EQ(paper.starts_run, 140);
  EXPECT_FALSE(paper.stalled);
  opt.stall_batches = 2;
  const auto stall = cal::calibrateMultiStart(prob, opt);
  EXPECT_TRUE(stall.stalled);
  EXPECT_EQ(stall.starts_run, 84 + 3 * 14);  // 84, then 3 batches: the third is compared with the first
  EXPECT_NEAR(stall.normalized_cost, paper.normalized_cost, 1e-6 * paper.normalized_cost);
}
