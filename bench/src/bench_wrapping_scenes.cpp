// Benchmark scenes of `sinew bench wrapping` (Scholz2015 Sec. 6.1, 6.3).
#include <sinew/error.hpp>
#include <sinew/bench/bench_wrapping_scenes.hpp>

#include <sinew/bench/bench_wrapping_belt.hpp>

#include <cmath>
#include <stdexcept>

namespace sinew::bench {
namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

// A sinusoid that starts at 0: A (sin(w t + phi) - sin(phi)), and its rate.
struct Sine {
  double amplitude, omega, phase;
  double value(double t) const { return amplitude * (std::sin(omega * t + phase) - std::sin(phase)); }
  double rate(double t) const { return amplitude * omega * std::cos(omega * t + phase); }
};

// Body-fixed X-Y-Z rotation R = Rx(a) Ry(b) Rz(c) and its angular velocity in G:
// w = a' x + b' Rx(a) y + c' Rx(a) Ry(b) z.
void xyzRotation(double a, double b, double c, double da, double db, double dc, Eigen::Matrix3d& R,
                 Eigen::Vector3d& w) {
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Rxy = Rx * Eigen::AngleAxisd(b, Eigen::Vector3d::UnitY()).toRotationMatrix();
  R = Rxy * Eigen::AngleAxisd(c, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  w = da * Eigen::Vector3d::UnitX() + db * Rx.col(1) + dc * Rxy.col(2);
}

// Sec. 6.1 geometry, in the body frame B of the sphere-cylinder pair (B's origin =
// sphere centre = the rotation centre; cylinder axis = B's z axis, like a humeral
// head on a humeral shaft).
constexpr double kSphereRadius = 0.08;    // Scholz2015 Sec. 6.1
constexpr double kCylinderRadius = 0.04;  // Scholz2015 Sec. 6.1
// Origin lateral-above the head, insertion on the far side of the shaft just
// below the head: the path runs over the lateral sphere, then half around the
// shaft; both contacts hold through the whole motion (no lift-off). The paper
// gives no coordinates; these are ours.
const Eigen::Vector3d kAccuracyOrigin_G(0.12, 0.04, 0.14);
const Eigen::Vector3d kAccuracyInsertion_B(-0.05, 0.0, -0.12);
const Eigen::Vector3d kSphereHint_B(0.0705, -0.0255, -0.0279);
const Eigen::Vector3d kCylinderHint_B(0.0, -0.04, -0.09);

}  // namespace

void accuracyScene(double t, SceneState& out) {
  // "Spatial sinusoidal rotations about the centre of the sphere" (Sec. 6.1): three
  // body-fixed angles, each a sinusoid of its own frequency: tilts of 0.2 rad and
  // 0.5 rad about the shaft axis (amplitudes and frequencies are not in the paper).
  const Sine a{0.20, kTwoPi * 0.30, 0.0}, b{0.20, kTwoPi * 0.20, 0.5}, c{0.50, kTwoPi * 0.25, 1.0};
  Eigen::Matrix3d R;
  Eigen::Vector3d w;
  xyzRotation(a.value(t), b.value(t), c.value(t), a.rate(t), b.rate(t), c.rate(t), R, w);

  out.t = t;
  out.origin_G = kAccuracyOrigin_G;
  out.v_origin_G.setZero();
  out.insertion_G = R * kAccuracyInsertion_B;
  out.v_insertion_G = w.cross(out.insertion_G);
  out.obstacles.resize(2);
  for (ObstacleState& o : out.obstacles) {
    o.X_GS.setIdentity();
    o.X_GS.linear() = R;
    o.v_GS.setZero();
    o.w_GS = w;
  }
  out.obstacles[0].shape = Shape::Sphere;
  out.obstacles[0].radius = kSphereRadius;
  out.obstacles[0].hint_G = R * kSphereHint_B;
  out.obstacles[1].shape = Shape::Cylinder;
  out.obstacles[1].radius = kCylinderRadius;
  out.obstacles[1].hint_G = R * kCylinderHint_B;
}

void speedScene(int n, double t, SceneState& out) {
  if (n < 1) throw Error("speedScene: need at least one cylinder");
  out.t = t;
  out.origin_G = Eigen::Vector3d(-3, 0, 0);
  out.insertion_G = Eigen::Vector3d(3.0 * n, 0, 0);
  out.v_origin_G.setZero();
  out.v_insertion_G.setZero();
  out.obstacles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double phi = 0.7 * i;
    const Sine tx{0.15, kTwoPi * 0.25, phi}, ty{0.15, kTwoPi * 0.35, phi + 1}, tz{0.15, kTwoPi * 0.30, phi + 2};
    const Sine rx{0.12, kTwoPi * 0.20, phi + 3}, ry{0.12, kTwoPi * 0.40, phi + 4}, rz{0.5, kTwoPi * 0.15, phi + 5};
    ObstacleState& o = out.obstacles[static_cast<std::size_t>(i)];
    o.shape = Shape::Cylinder;
    o.radius = 1;
    Eigen::Matrix3d R;
    xyzRotation(rx.value(t), ry.value(t), rz.value(t), rx.rate(t), ry.rate(t), rz.rate(t), R, o.w_GS);
    const Eigen::Vector3d centre(3.0 * i + tx.value(t), ty.value(t), tz.value(t));
    o.X_GS.setIdentity();
    o.X_GS.linear() = R;
    o.X_GS.translation() = centre;
    o.v_GS = Eigen::Vector3d(tx.rate(t), ty.rate(t), tz.rate(t));
    o.hint_G = centre + Eigen::Vector3d(0, i % 2 == 0 ? 1.0 : -1.0, 0);
  }
}

void weavingScene(int n, double t, SceneState& out) {
  if (n < 1) throw Error("weavingScene: need at least one cylinder");
  out.t = t;
  out.origin_G = Eigen::Vector3d(-3, 0, 0);
  out.insertion_G = Eigen::Vector3d(3.0 * n, 0, 0.6 * (n + 1));
  out.v_origin_G.setZero();
  out.v_insertion_G.setZero();
  out.obstacles.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    ObstacleState& o = out.obstacles[static_cast<std::size_t>(i)];
    o.shape = Shape::Cylinder;
    o.radius = 1;
    const double y = 0.1 * std::sin(kTwoPi * t + 0.7 * i);
    o.X_GS.setIdentity();
    o.X_GS.translation() = Eigen::Vector3d(3.0 * i, y, 0);
    o.v_GS = Eigen::Vector3d(0, 0.1 * kTwoPi * std::cos(kTwoPi * t + 0.7 * i), 0);
    o.w_GS.setZero();
    o.hint_G = o.X_GS.translation() + Eigen::Vector3d(0, i % 2 == 0 ? 1.0 : -1.0, 0);
  }
}

double exactParallelCylinderLength(const SceneState& s,
                                   std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>* contacts_S) {
  const Eigen::Vector2d O = s.origin_G.head<2>(), I = s.insertion_G.head<2>();
  const Eigen::Vector2d d0 = (I - O).normalized();
  std::vector<BeltCircle> circles;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    const ObstacleState& o = s.obstacles[i];
    const Eigen::Vector3d axis = o.X_GS.linear().col(2);
    if (o.shape != Shape::Cylinder || std::abs(axis.z()) < 1 - 1e-14)
      throw Error("exactParallelCylinderLength: obstacle " + std::to_string(i) +
                                  " is not a cylinder parallel to ground z");
    BeltCircle c;
    c.centre = o.X_GS.translation().head<2>();
    c.radius = o.radius;
    // The hint fixes the side: a centre on the left of the travel direction means
    // the path turns counter-clockwise around the circle.
    const Eigen::Vector2d to_centre = c.centre - o.hint_G.head<2>();
    c.turn = d0.x() * to_centre.y() - d0.y() * to_centre.x() > 0 ? 1 : -1;
    circles.push_back(c);
  }
  const BeltSolution belt = solvePlanarBelt(O, circles, I);
  const double dz = s.insertion_G.z() - s.origin_G.z();
  if (contacts_S) {
    // Unrolled, the path is one straight line: z grows linearly with the planar
    // arc length.
    contacts_S->clear();
    for (std::size_t i = 0; i < circles.size(); ++i) {
      const Eigen::Isometry3d X_SG = s.obstacles[i].X_GS.inverse();
      const Eigen::Vector3d P_G(belt.P[i].x(), belt.P[i].y(), s.origin_G.z() + dz * belt.s_P[i] / belt.length);
      const Eigen::Vector3d Q_G(belt.Q[i].x(), belt.Q[i].y(), s.origin_G.z() + dz * belt.s_Q[i] / belt.length);
      contacts_S->emplace_back(X_SG * P_G, X_SG * Q_G);
    }
  }
  return std::sqrt(belt.length * belt.length + dz * dz);
}

}  // namespace sinew::bench
