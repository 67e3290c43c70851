// Planar belt problem: the exact shortest path from a point O over an ordered list
// of circles (each passed on a given side) to a point I, as tangent - arc - tangent
// pieces. It is the oracle of the weaving-cylinders benchmark: parallel cylinders
// unroll to this problem (see exactParallelCylinderLength).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace sinew::bench {

/// A circle of the belt. turn = +1: the path turns counter-clockwise around it (the
/// circle lies on the path's left); turn = -1: clockwise (circle on the right).
struct BeltCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double radius = 1;  ///< [m] > 0
  int turn = 1;
};

struct BeltSolution {
  double length = 0;                   ///< total: straight pieces + arcs [m]
  std::vector<Eigen::Vector2d> P, Q;   ///< per circle: where the path arrives / leaves
  std::vector<double> arc_length;      ///< per circle [m]
  std::vector<double> s_P, s_Q;        ///< arc-length position of P_i, Q_i along the path [m]
};

/// Throws std::invalid_argument if a tangent does not exist (circles overlap in a
/// way that leaves no common tangent of the requested kind).
BeltSolution solvePlanarBelt(const Eigen::Vector2d& origin, const std::vector<BeltCircle>& circles,
                             const Eigen::Vector2d& insertion);

}  // namespace sinew::bench
