// Chain kinematics and the obstacle-set path against the engine (Simbody + NGV),
// smooth vs non-smooth, and the exact Jacobian against central differences.
#include <gtest/gtest.h>

#include <sinew/calibration/calibrate.hpp>
#include <sinew/calibration/obstacle_set.hpp>
#include <sinew/engine/engine.hpp>
#include <sinew/models/model.hpp>

#include "../common/finite_difference.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

namespace cal = sinew::calibration;

namespace {

const sinew::models::Model& arm26() {
  static const sinew::models::Model m = sinew::models::readOsim(SINEW_DATA_DIR "/arm26/arm26.osim");
  return m;
}

std::vector<Eigen::VectorXd> sampleQ(int n) {
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(2);
    q << -0.4 + 1.6 * std::fmod(0.618 * i, 1.0), 0.05 + 2.1 * std::fmod(0.414 * i + 0.1, 1.0);
    qs.push_back(q);
  }
  return qs;
}

struct Fixture {
  cal::Chain chain{arm26()};
  cal::MusclePath path;
  cal::MuscleProblem prob;
  Eigen::MatrixXd engine_r_mm;   // N x ncoords
  Eigen::VectorXd engine_L;
  Fixture(const std::string& muscle, cal::StructureKind kind, int n, const std::set<std::string>& idle = {},
          bool cold = false) {
    sinew::engine::Engine e(arm26());
    std::map<std::string, int> seg;
    for (const auto& a : e.wrapAssignments())
      if (a.muscle == muscle) seg[a.pathwrap] = a.segment;
    path = cal::buildMusclePath(arm26(), chain, muscle, kind, seg, idle);
    prob.path = &path;
    prob.chain = &chain;
    const int mi = [&] {
      for (int i = 0; i < e.numMuscles(); ++i)
        if (e.muscleNames()[i] == muscle) return i;
      return -1;
    }();
    const auto qs = sampleQ(n);
    engine_r_mm.resize(n, static_cast<Eigen::Index>(path.coordinates.size()));
    engine_L.resize(n);
    for (int i = 0; i < n; ++i) {
      if (cold) e.resetWarmStarts();
      e.setFrame(0, qs[i], Eigen::VectorXd::Zero(2));
      prob.poses.push_back(chain.calcPose(qs[i]));
      for (size_t k = 0; k < path.coordinates.size(); ++k)
        engine_r_mm(i, static_cast<Eigen::Index>(k)) = 1e3 * e.momentArms()(path.coordinates[k], mi);
      engine_L[i] = e.muscleLengths()[mi];
    }
    prob.target_mm = engine_r_mm;
  }
};

cal::Smoothing hard() {
  cal::Smoothing s;
  s.smooth = false;
  return s;
}

// Flip every cylinder axis where that fits the targets better (the obstacle set
// wraps counter-clockwise about z; the model's cylinders do not say which way).
Eigen::VectorXd orientedReference(const Fixture& f) {
  Eigen::VectorXd best = f.path.p_reference;
  double best_cost = cal::costJ(f.prob, best, hard());
  const int nc = static_cast<int>(f.path.cylinders.size());
  for (int mask = 1; mask < (1 << nc); ++mask) {
    Eigen::VectorXd p = f.path.p_reference;
    for (int c = 0; c < nc; ++c)
      if (mask & (1 << c)) {
        const int i = f.path.cylinders[c].param;
        p[i + 4] += M_PI;
        p[i + 5] = -p[i + 5];
      }
    const double J = cal::costJ(f.prob, p, hard());
    if (J < best_cost) best_cost = J, best = p;
  }
  return best;
}

}  // namespace

TEST(Chain, StraightPathMatchesEngine) {
  // BICshort has no wrapping: lengths and moment arms must equal the engine's.
  Fixture f("BICshort", cal::StructureKind::Original, 12);
  ASSERT_EQ(f.path.coordinates.size(), 2u);
  const Eigen::MatrixXd r = cal::evalMomentArmsMm(f.prob, f.path.p_reference, hard());
  EXPECT_LT((r - f.engine_r_mm).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_GT(f.engine_r_mm.cwiseAbs().maxCoeff(), 1.0);  // not vacuous: moment arms of mm size
  // Lengths include the rigid segments the structure leaves out: compare differences.
  const Eigen::VectorXd L = cal::evalLengths(f.prob, f.path.p_reference, hard());
  const Eigen::VectorXd dL = L - f.engine_L;
  EXPECT_LT(dL.maxCoeff() - dL.minCoeff(), 1e-12);
}

TEST(ObstacleSet, CylinderPathsMatchEngineGeodesics) {
  // On a cylinder the obstacle-set wrap is the geodesic NGV finds: moment arms agree.
  for (const char* m : {"TRIlat", "TRImed", "BRA"}) {
    Fixture f(m, cal::StructureKind::Original, 16);
    ASSERT_EQ(f.path.cylinders.size(), 1u) << m;
    const Eigen::VectorXd p = orientedReference(f);
    const Eigen::MatrixXd r = cal::evalMomentArmsMm(f.prob, p, hard());
    EXPECT_LT((r - f.engine_r_mm).cwiseAbs().maxCoeff(), 1e-5) << m << "\n" << r << "\n--\n" << f.engine_r_mm;
    // The smooth form differs from the non-smooth one by far less than the 0.01 mm target.
    const Eigen::MatrixXd rs = cal::evalMomentArmsMm(f.prob, p, cal::Smoothing{});
    EXPECT_LT((rs - r).cwiseAbs().maxCoeff(), 1e-3) << m;
  }
}

TEST(ObstacleSet, TrilongWithoutIdleEllipsoidMatchesEngine) {
  // TRIlonghh never touches TRIlong's path (engine, sampled poses): left out, the
  // original structure is two single-cylinder segments (TRIlongglen on the
  // base-humerus segment, TRI on humerus-ulna) and reproduces the engine, with warm
  // starts and cold (Engine::resetWarmStarts). Shoulder -0.4..1.2 rad: above it the
  // engine wraps the 3 mm TRIlongglen either way round, the obstacle set one way.
  for (bool cold : {false, true}) {
    Fixture f("TRIlong", cal::StructureKind::Original, 40, {"TRIlonghh"}, cold);
    ASSERT_EQ(f.path.cylinders.size(), 2u);
    EXPECT_EQ(f.path.dim, 24);
    const Eigen::VectorXd p = orientedReference(f);
    const Eigen::MatrixXd r = cal::evalMomentArmsMm(f.prob, p, hard());
    EXPECT_LT((r - f.engine_r_mm).cwiseAbs().maxCoeff(), 1e-5) << "cold " << cold << "\n" << r << "\n--\n" << f.engine_r_mm;
  }
  Fixture f("TRIlong", cal::StructureKind::Original, 16, {"TRIlonghh"});
  // Shoulder and elbow are separable: base-humerus and humerus-ulna segments share
  // no anchor and no coordinate.
  const auto blocks = cal::separableBlocks(f.path, f.chain);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].params.size() + blocks[1].params.size(), 24u);
  ASSERT_EQ(blocks[0].columns.size(), 1u);
  ASSERT_EQ(blocks[1].columns.size(), 1u);
  EXPECT_NE(blocks[0].columns[0], blocks[1].columns[0]);
}

TEST(ObstacleSet, SeparableBlocksAreIndependent) {
  // J = sum_b J_b(p_b): taking one block's parameters from another random point
  // changes exactly that block's moment arms (separableBlocks, used by the
  // multi-start to combine blocks across starts).
  struct Case {
    const char* muscle;
    cal::StructureKind kind;
    std::set<std::string> idle;
    size_t blocks;
  };
  for (const Case& c : {Case{"TRIlong", cal::StructureKind::Original, {"TRIlonghh"}, 2},
                        Case{"BIClong", cal::StructureKind::Original, {}, 2},
                        Case{"BICshort", cal::StructureKind::Original, {}, 2},
                        Case{"TRIlat", cal::StructureKind::Original, {}, 1},
                        Case{"BIClong", cal::StructureKind::Modified, {}, 1}}) {
    Fixture f(c.muscle, c.kind, 12, c.idle);
    const auto blocks = cal::separableBlocks(f.path, f.chain);
    ASSERT_EQ(blocks.size(), c.blocks) << c.muscle;
    std::vector<int> seen(static_cast<size_t>(f.path.dim), 0), cols(f.path.coordinates.size(), 0);
    for (const auto& b : blocks) {
      for (int i : b.params) ++seen[static_cast<size_t>(i)];
      for (int k : b.columns) ++cols[static_cast<size_t>(k)];
    }
    for (int n : seen) EXPECT_EQ(n, 1) << c.muscle << ": every parameter in exactly one block";
    for (int n : cols) EXPECT_EQ(n, 1) << c.muscle << ": every moment arm in exactly one block";
    const Eigen::VectorXd p1 = cal::randomInitialPoint(f.path, f.chain, 7, 0);
    const Eigen::VectorXd p2 = cal::randomInitialPoint(f.path, f.chain, 7, 1);
    const Eigen::MatrixXd r1 = cal::evalMomentArmsMm(f.prob, p1, hard());
    const Eigen::MatrixXd r2 = cal::evalMomentArmsMm(f.prob, p2, hard());
    for (const auto& b : blocks) {
      Eigen::VectorXd mixed = p1;
      for (int i : b.params) mixed[i] = p2[i];
      const Eigen::MatrixXd rm = cal::evalMomentArmsMm(f.prob, mixed, hard());
      for (int k = 0; k < static_cast<int>(f.path.coordinates.size()); ++k) {
        const bool in_b = std::find(b.columns.begin(), b.columns.end(), k) != b.columns.end();
        const Eigen::MatrixXd& expect = in_b ? r2 : r1;
        EXPECT_LT((rm.col(k) - expect.col(k)).cwiseAbs().maxCoeff(), 1e-9) << c.muscle << " column " << k;
        if (c.blocks > 1 && in_b) {  // not vacuous: the two points differ in this moment arm
          EXPECT_GT((r1.col(k) - r2.col(k)).cwiseAbs().maxCoeff(), 1e-3) << c.muscle << " column " << k;
        }
      }
    }
  }
}

namespace {

// Compares each column of the exact Jacobian at p with the five-point central
// difference (through the shared helper's finiteDifference) at the best of
// several steps. Returns the number of columns that are not ~0.
int checkJacobianColumns(const Fixture& f, const cal::MuscleProblem& prob, const Eigen::VectorXd& p,
                         const std::string& what) {
  int columns = 0;
  const int nres = static_cast<int>(prob.poses.size() * f.path.coordinates.size());
  Eigen::VectorXd res(nres);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac(nres, f.path.dim);
  cal::evalResiduals(prob, p.data(), res.data(), jac.data());
  EXPECT_TRUE(jac.allFinite()) << what;
  auto at = [&](int j, double d) {
    Eigen::VectorXd q = p, out(nres);
    q[j] += d;
    cal::evalResiduals(prob, q.data(), out.data(), nullptr);
    return out;
  };
  // (f(h) - f(-h)) / 2h of f = (8 r(h/2) - r(h)) / 3 is the five-point stencil of r.
  auto five = [&](int j, double d) -> Eigen::VectorXd { return (8 * at(j, d / 2) - at(j, d)) / 3; };
  std::vector<Eigen::MatrixXd> fds;
  for (double h : {1e-2, 3e-3, 1e-3, 3e-4, 1e-4, 3e-5, 1e-5})
    fds.push_back(sinew::wrapping::testing::finiteDifference(five, f.path.dim, h));
  for (int j = 0; j < f.path.dim; ++j) {
    const double scale = 1.0 + jac.col(j).lpNorm<Eigen::Infinity>();
    double best = 1e300;
    for (const auto& fd : fds) best = std::min(best, (fd.col(j) - jac.col(j)).lpNorm<Eigen::Infinity>() / scale);
    EXPECT_LT(best, 1e-6) << what << " column " << j << " (" << f.path.param_names[j] << ")";
    if (jac.col(j).lpNorm<Eigen::Infinity>() > 1e-8) {
      ++columns;
      EXPECT_GT((at(j, 1e-3) - at(j, -1e-3)).lpNorm<Eigen::Infinity>(), 0.0) << "perturbation had no effect";
    }
  }
  return columns;
}

}  // namespace

TEST(ObstacleSet, ExactJacobianMatchesCentralDifferences) {
  // Random parameter sets put anchors next to cylinder surfaces, where the tangent
  // length sqrt(rho^2 - R^2) bends sharply, and the residuals carry ~1e-10 mm of
  // rounding: no single difference step is clean everywhere (checkJacobianColumns).
  int columns = 0;
  // Single-cylinder paths at the calibration's random initial points; paths with a
  // two-cylinder segment near their initial values (the two-cylinder sweep is a
  // contraction only for separated cylinders, see obstacle_set.hpp).
  std::mt19937 rng(3);
  for (auto [m, kind] : {std::pair{"TRIlat", cal::StructureKind::Original}, std::pair{"BRA", cal::StructureKind::Modified},
                         std::pair{"TRIlong", cal::StructureKind::Original}, std::pair{"BIClong", cal::StructureKind::Modified}}) {
    Fixture f(m, kind, 8);
    const bool two = f.path.cylinders.size() > 1;
    for (int s = 0; s < 4; ++s) {
      Eigen::VectorXd p = cal::randomInitialPoint(f.path, f.chain, 7, s);
      if (two) {
        p = f.path.p_initial;
        for (int i = 0; i < f.path.dim; ++i) p[i] += std::uniform_real_distribution<double>(-2, 2)(rng) * (i % 6 >= 4 ? 0.05 : 1.0);
      }
      columns += checkJacobianColumns(f, f.prob, p, std::string(m) + " start " + std::to_string(s));
    }
  }
  EXPECT_GT(columns, 100);  // not vacuous
}

TEST(ObstacleSet, ImplicitDoubleCylinderMatchesSweptJets) {
  // The double-cylinder fixed point with implicitly differentiated Jets (default)
  // against the earlier scheme (every sweep on Jets + 12 settling sweeps): the
  // same moment arms to 1e-9 mm and the same Jacobian to 1e-9 relative, smooth
  // and non-smooth; the central-difference check of the Jacobian itself is
  // ExactJacobianMatchesCentralDifferences (TRIlong and BIClong there).
  std::mt19937 rng(11);
  int compared = 0;
  for (auto [m, kind] : {std::pair{"TRIlong", cal::StructureKind::Original}, std::pair{"BIClong", cal::StructureKind::Modified},
                         std::pair{"TRIlong", cal::StructureKind::DoubleCylinder}}) {
    Fixture f(m, kind, 8);
    ASSERT_TRUE(std::any_of(f.path.segments.begin(), f.path.segments.end(),
                            [](const cal::SegmentDef& s) { return s.cylinders.size() == 2; })) << m;
    const int nres = static_cast<int>(f.prob.poses.size() * f.path.coordinates.size());
    for (int s = 0; s < 6; ++s) {
      Eigen::VectorXd p = f.path.p_initial;
      for (int i = 0; i < f.path.dim; ++i)
        p[i] += std::uniform_real_distribution<double>(-3, 3)(rng) * (i % 6 >= 4 ? 0.05 : 1.0);
      using RowJac = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
      Eigen::VectorXd r_new(nres), r_old(nres), v_new(nres), v_old(nres);
      RowJac j_new(nres, f.path.dim), j_old(nres, f.path.dim);
      cal::MuscleProblem old = f.prob;
      old.smoothing.implicit_fixed_point = false;
      cal::evalResiduals(f.prob, p.data(), r_new.data(), j_new.data());
      cal::evalResiduals(old, p.data(), r_old.data(), j_old.data());
      cal::evalResiduals(f.prob, p.data(), v_new.data(), nullptr);
      cal::evalResiduals(old, p.data(), v_old.data(), nullptr);
      EXPECT_LT((r_new - r_old).lpNorm<Eigen::Infinity>(), 1e-9) << m << " set " << s;
      EXPECT_LT((v_new - v_old).lpNorm<Eigen::Infinity>(), 1e-9) << m << " set " << s;
      EXPECT_LT((v_new - r_new).lpNorm<Eigen::Infinity>(), 1e-9) << m << " set " << s;
      EXPECT_LT((j_new - j_old).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + j_old.lpNorm<Eigen::Infinity>())) << m << " set " << s;
      const Eigen::MatrixXd h_new = cal::evalMomentArmsMm(f.prob, p, hard());
      cal::Smoothing h_old = hard();
      h_old.implicit_fixed_point = false;
      EXPECT_LT((h_new - cal::evalMomentArmsMm(f.prob, p, h_old)).cwiseAbs().maxCoeff(), 1e-9) << m;
      EXPECT_GT(j_old.lpNorm<Eigen::Infinity>(), 1e-3);  // not vacuous
      ++compared;
    }
  }
  EXPECT_EQ(compared, 18);
}

TEST(ObstacleSet, SegmentJetsMatchWholePathJets) {
  // Multi-segment paths: the Jacobian assembled segment by segment (Jets of each
  // segment's own parameters) equals the one-Jet-through-the-path Jacobian.
  std::mt19937 rng(5);
  for (const char* m : {"TRIlong", "BIClong", "BICshort"}) {
    Fixture f(m, cal::StructureKind::Original, 8);
    ASSERT_GT(f.path.segments.size(), 1u) << m;
    const int nres = static_cast<int>(f.prob.poses.size() * f.path.coordinates.size());
    for (int s = 0; s < 3; ++s) {
      Eigen::VectorXd p = f.path.p_initial;
      for (int i = 0; i < f.path.dim; ++i)
        p[i] += std::uniform_real_distribution<double>(-3, 3)(rng) * (i % 6 >= 4 ? 0.05 : 1.0);
      using RowJac = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
      Eigen::VectorXd r_seg(nres), r_all(nres);
      RowJac j_seg(nres, f.path.dim), j_all(nres, f.path.dim);
      cal::MuscleProblem whole = f.prob;
      whole.smoothing.segment_jets = false;
      cal::evalResiduals(f.prob, p.data(), r_seg.data(), j_seg.data());
      cal::evalResiduals(whole, p.data(), r_all.data(), j_all.data());
      EXPECT_LT((r_seg - r_all).lpNorm<Eigen::Infinity>(), 1e-9) << m;
      EXPECT_LT((j_seg - j_all).lpNorm<Eigen::Infinity>(), 1e-9 * (1 + j_all.lpNorm<Eigen::Infinity>())) << m;
      EXPECT_GT(j_all.lpNorm<Eigen::Infinity>(), 1e-3) << m;
    }
  }
}

namespace {

TEST(ObstacleSet, NonSmoothAnchorInsideCylinderMeansNoWrap) {
  // Cylinder R = 10 mm about z; P inside (5 mm from the axis), S outside on the
  // far side, so a wrap from the pushed-out P would be long. OpenSim and the
  // engine skip a wrap with an end point inside: the non-smooth method must too
  // with inside_anchor_unwraps (straight P -> S, weight 0); by default (Chen2025)
  // P is pushed to the surface (Eqs. 5-7 with a hard step) and the path wraps.
  const double R = 0.01;
  const cal::V3<double> P(0.005, 0.0, 0.0), S(-0.05, -0.001, 0.02);
  cal::Smoothing sm = hard();
  sm.inside_anchor_unwraps = true;
  const auto W = cal::detail::wrapCylinder<double>(P, S, R, sm);
  EXPECT_EQ(W.weight, 0.0);
  EXPECT_EQ(W.arc, 0.0);
  EXPECT_EQ((W.P - P).norm(), 0.0);   // not pushed
  EXPECT_EQ((W.Tp - P).norm(), 0.0);  // the straight line starts at P itself
  EXPECT_EQ((W.Q - S).norm(), 0.0);
  const auto Wp = cal::detail::wrapCylinder<double>(P, S, R, hard());
  EXPECT_NEAR(Wp.P.head<2>().norm(), R, 1e-12);  // pushed to the surface
  // The smooth method pushes by default (Chen2025) ...
  const auto Ws = cal::detail::wrapCylinder<double>(P, S, R, cal::Smoothing{});
  EXPECT_GT(Ws.P.head<2>().norm(), 0.9 * R);
  EXPECT_GT(Ws.weight, 0.99);
  // ... and with inside_anchor_unwraps switches the wrap off by the anchor's soft
  // step instead: the straight line from P as given, as the non-smooth method.
  cal::Smoothing su;
  su.inside_anchor_unwraps = true;
  const auto Wu = cal::detail::wrapCylinder<double>(P, S, R, su);
  EXPECT_LT(Wu.weight, 1e-12);
  EXPECT_LT(Wu.arc, 1e-12);
  EXPECT_EQ((Wu.P - P).norm(), 0.0);
  EXPECT_LT((Wu.Tp - P).norm(), 1e-12);
  EXPECT_LT((Wu.Q - S).norm(), 1e-12);
}

TEST(ObstacleSet, SmoothUnwrapRuleEqualsPushWithAnchorsOutside) {
  // Anchors 2 mm and more outside a 10 mm cylinder: the rule changes nothing
  // (f(d) = 1 to double precision for d >= 40 mm^2).
  const double R = 0.01;
  cal::Smoothing su;
  su.inside_anchor_unwraps = true;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-0.06, 0.06);
  int wrapped = 0;
  for (int k = 0; k < 200; ++k) {
    const cal::V3<double> P(U(rng), U(rng), U(rng)), S(U(rng), U(rng), U(rng));
    if (P.head<2>().norm() < R + 0.002 || S.head<2>().norm() < R + 0.002) continue;
    const auto Wd = cal::detail::wrapCylinder<double>(P, S, R, cal::Smoothing{});
    const auto Wu = cal::detail::wrapCylinder<double>(P, S, R, su);
    EXPECT_NEAR(Wu.weight, Wd.weight, 1e-12);
    EXPECT_LT((Wu.Q - Wd.Q).norm(), 1e-12);
    EXPECT_LT((Wu.Tp - Wd.Tp).norm(), 1e-12);
    EXPECT_NEAR(Wu.arc, Wd.arc, 1e-12);
    wrapped += Wd.weight > 0.5 ? 1 : 0;
  }
  EXPECT_GT(wrapped, 10);  // not vacuous
}

TEST(ObstacleSet, ExactJacobianWithUnwrapRuleMatchesCentralDifferences) {
  // The smooth unwrap rule multiplies the switch by the anchors' soft steps: its
  // Jets must stay exact (single and double cylinder paths).
  int columns = 0;
  for (auto [m, kind] : {std::pair{"BRA", cal::StructureKind::Modified}, std::pair{"TRIlong", cal::StructureKind::Original}}) {
    Fixture f(m, kind, 6);
    cal::MuscleProblem prob = f.prob;
    prob.smoothing.inside_anchor_unwraps = true;
    for (int s = 0; s < 2; ++s) {
      Eigen::VectorXd p = f.path.cylinders.size() > 1 ? f.path.p_initial : cal::randomInitialPoint(f.path, f.chain, 11, s);
      if (f.path.cylinders.size() > 1) p.array() += 0.5 * (s + 1);
      columns += checkJacobianColumns(f, prob, p, std::string(m) + " unwrap start " + std::to_string(s));
    }
  }
  EXPECT_GT(columns, 30);
}

TEST(ObstacleSet, ClearanceResidualsMeasureHowFarAnAnchorIsInside) {
  // BRA (original structure: one cylinder, TRI): put the first anchor 0.3 R from
  // the cylinder's axis at the first configuration; its residual is w (0.7 R + c),
  // the other anchor's (well outside) 0.
  Fixture f("BRA", cal::StructureKind::Original, 1);
  ASSERT_EQ(cal::clearanceCount(f.path), 2);
  Eigen::VectorXd p = f.path.p_reference;
  const auto& cd = f.path.cylinders[0];
  const cal::ChainPose& pose = f.prob.poses[0];
  const cal::AnchorDef& a = f.path.anchors[static_cast<size_t>(f.path.segments[0].anchor_a)];
  Eigen::Matrix3d R_GC;
  Eigen::Vector3d o_GC;
  cal::detail::cylinderFrame<double>(pose, cd, p.data(), R_GC, o_GC);
  // Anchor a (body a.body) placed 0.3 R from the axis.
  const Eigen::Vector3d inside = o_GC + 0.3e-3 * p[cd.param] * R_GC.col(0);
  p.segment<3>(a.param) = 1e3 * (pose.R_GB[a.body].transpose() * (inside - pose.p_GB[a.body]));
  f.prob.anchor_clearance_mm = 1.0;
  f.prob.clearance_weight = 10.0;
  const Eigen::MatrixXd r = cal::evalClearance(f.prob, p);
  ASSERT_EQ(r.rows(), 1);
  EXPECT_NEAR(r(0, 0), 10.0 * (0.7 * p[cd.param] + 1.0), 1e-6);
  EXPECT_EQ(r(0, 1), 0.0);
  // Exact Jacobian (one Jet<9> per active residual) against central differences,
  // at 8 configurations (some rows active, some not).
  Fixture g("BRA", cal::StructureKind::Original, 8);
  g.prob.anchor_clearance_mm = 1.0;
  g.prob.clearance_weight = 10.0;
  const int m = 8 * cal::clearanceCount(g.path), dim = g.path.dim;
  Eigen::VectorXd res(m);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> jac(m, dim);
  cal::evalClearanceResiduals(g.prob, p.data(), res.data(), jac.data());
  int active = 0;
  for (int i = 0; i < m; ++i) active += res[i] > 0 ? 1 : 0;
  ASSERT_GT(active, 0);
  for (int j = 0; j < dim; ++j) {
    const double h = 1e-5;
    Eigen::VectorXd qp = p, qm = p, rp(m), rm(m);
    qp[j] += h;
    qm[j] -= h;
    cal::evalClearanceResiduals(g.prob, qp.data(), rp.data(), nullptr);
    cal::evalClearanceResiduals(g.prob, qm.data(), rm.data(), nullptr);
    const Eigen::VectorXd fd = (rp - rm) / (2 * h);
    EXPECT_LT((fd - jac.col(j)).lpNorm<Eigen::Infinity>(), 1e-6 * (1 + jac.col(j).lpNorm<Eigen::Infinity>()))
        << "column " << j << " (" << g.path.param_names[j] << ")";
  }
  EXPECT_GT(jac.lpNorm<Eigen::Infinity>(), 1.0);  // not vacuous
}

TEST(ObstacleSet, ClearanceKeepsAnchorsOutsideInTheFit) {
  // BRA, original structure, a start with its first anchor 0.3 R from the cylinder's axis
  // at the first configuration: with anchor_clearance_mm the solve ends with every
  // anchor outside every cylinder at every configuration (residual < w c).
  Fixture f("BRA", cal::StructureKind::Original, 8);
  Eigen::VectorXd p = f.path.p_reference;
  const auto& cd = f.path.cylinders[0];
  const cal::AnchorDef& a = f.path.anchors[static_cast<size_t>(f.path.segments[0].anchor_a)];
  Eigen::Matrix3d R_GC;
  Eigen::Vector3d o_GC;
  cal::detail::cylinderFrame<double>(f.prob.poses[0], cd, p.data(), R_GC, o_GC);
  const Eigen::Vector3d inside = o_GC + 0.3e-3 * p[cd.param] * R_GC.col(0);  // 0.3 R from the axis
  p.segment<3>(a.param) = 1e3 * (f.prob.poses[0].R_GB[a.body].transpose() * (inside - f.prob.poses[0].p_GB[a.body]));
  f.prob.anchor_clearance_mm = 1.0;
  f.prob.clearance_weight = 10.0;
  f.prob.smoothing.inside_anchor_unwraps = true;
  ASSERT_GT(cal::evalClearance(f.prob, p).maxCoeff(), 10.0);  // starts inside
  for (auto g : {cal::Gradient::Analytic, cal::Gradient::Numeric}) {
    cal::SolveOptions so;
    so.gradient = g;
    so.bounds = false;  // the start itself is outside the +-30 mm anchor box
    const cal::SolveResult r = cal::solveFrom(f.prob, p, so);
    ASSERT_TRUE(std::isfinite(r.cost)) << cal::toString(g);
    EXPECT_LT(cal::evalClearance(f.prob, r.p).maxCoeff(), 10.0) << cal::toString(g);
  }
}

}  // namespace
