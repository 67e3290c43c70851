// Temporary: replaced by the NGV solver within the hour.
#include <sinew/wrapping/path.hpp>

namespace sinew::wrapping {
namespace detail {
struct Workspace {};
void WorkspaceDeleter::operator()(Workspace* w) const { delete w; }
}  // namespace detail

const char* toString(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged: return "converged";
    case SolveStatus::MaxIterations: return "max_iterations";
    case SolveStatus::Failed: return "failed";
  }
  return "failed";
}

PathSolution solvePath(const PathProblem& problem, WarmStart&, const SolverOptions&) {
  PathSolution s;
  s.status = SolveStatus::Failed;
  s.length = (problem.insertion_G - problem.origin_G).norm();
  s.message = "solver not implemented yet";
  return s;
}

std::vector<Eigen::Vector3d> samplePath(const PathProblem& problem, const WarmStart&, int) {
  return {problem.origin_G, problem.insertion_G};
}
}  // namespace sinew::wrapping
