// solvePath never lets a surface's exception escape: a shooter that throws
// (e.g. a numeric surface's integration failure) gives status Failed, a finite
// straight-line length and a message, and the next solve starts cold.
#include <cmath>
#include <memory>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sinew/wrapping/path.hpp"
#include "sinew/wrapping/surface.hpp"

namespace w = sinew::wrapping;

namespace {

// A sphere whose shooting fails on demand.
class FlakySphere : public w::Surface {
 public:
  explicit FlakySphere(double r) : sphere_(r) {}
  mutable bool fail = false;
  std::string typeName() const override { return "flaky_sphere"; }
  void shoot(const w::GeodesicParams& g, w::GeodesicEnds& out, std::vector<Eigen::Vector3d>* s) const override {
    if (fail) throw std::runtime_error("integration failed (test)");
    sphere_.shoot(g, out, s);
  }
  double signedDistance(const Eigen::Vector3d& p) const override { return sphere_.signedDistance(p); }
  Eigen::Vector3d projectToSurface(const Eigen::Vector3d& p) const override { return sphere_.projectToSurface(p); }
  Eigen::Vector3d normal(const Eigen::Vector3d& x) const override { return sphere_.normal(x); }
  void curvatures(const Eigen::Vector3d& x, const Eigen::Vector3d& d, double& kn, double& tau) const override {
    sphere_.curvatures(x, d, kn, tau);
  }

 private:
  w::SphereSurface sphere_;
};

TEST(SolverException, ShootFailureIsReportedNotThrown) {
  auto surf = std::make_shared<FlakySphere>(1.0);
  w::PathProblem pb;
  pb.origin_G = Eigen::Vector3d(-3, 0.2, 0);
  pb.insertion_G = Eigen::Vector3d(3, 0.2, 0);
  w::Obstacle o;
  o.surface = surf;
  o.X_GS = Eigen::Isometry3d::Identity();
  o.name = "flaky";
  pb.obstacles.push_back(o);

  w::WarmStart warm;
  const w::PathSolution ok = w::solvePath(pb, warm);
  ASSERT_EQ(ok.status, w::SolveStatus::Converged);
  ASSERT_TRUE(ok.obstacles[0].in_contact);
  const double straight = (pb.insertion_G - pb.origin_G).norm();
  EXPECT_GT(ok.length, straight);

  surf->fail = true;
  w::PathSolution bad;
  ASSERT_NO_THROW(bad = w::solvePath(pb, warm));
  EXPECT_EQ(bad.status, w::SolveStatus::Failed);
  EXPECT_TRUE(std::isfinite(bad.length));
  EXPECT_NEAR(bad.length, straight, 1e-12);
  EXPECT_NE(bad.message.find("integration failed"), std::string::npos) << bad.message;
  EXPECT_FALSE(warm.valid);

  surf->fail = false;
  const w::PathSolution again = w::solvePath(pb, warm);
  EXPECT_EQ(again.status, w::SolveStatus::Converged);
  EXPECT_NEAR(again.length, ok.length, 1e-9);
}

}  // namespace
