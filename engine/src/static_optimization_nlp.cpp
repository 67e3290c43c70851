// Block-diagonal Ipopt TNLP for static optimization (see static_optimization.hpp
// for the problem (1)–(3) and static_optimization_nlp.hpp for the layout).
#include "static_optimization_nlp.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <utility>

namespace sinew::engine::detail {

namespace {

// Ipopt treats |bound| >= 1e19 as infinite (nlp_lower/upper_bound_inf defaults);
// models::kUnbounded (1e300, OpenSim's "infinity") and inf map to it.
constexpr double kIpoptInfinity = 2e19;
// Floor of |a| in the Hessian p(p-1)|a|^(p-2) for 1 <= p < 2, where it is unbounded at 0.
constexpr double kHessianActivationFloor = 1e-8;

double finiteOrIpoptInf(double v) {
  if (v >= 1e19) return kIpoptInfinity;
  if (v <= -1e19) return -kIpoptInfinity;
  return v;
}

class CallbackTimer {
 public:
  explicit CallbackTimer(double& sink) : sink_(sink), start_(std::chrono::steady_clock::now()) {}
  ~CallbackTimer() {
    sink_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  CallbackTimer(const CallbackTimer&) = delete;
  CallbackTimer& operator=(const CallbackTimer&) = delete;

 private:
  double& sink_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace

BlockSONlp::BlockSONlp(const SOProblem& problem, std::vector<int> frames, Eigen::VectorXd x0)
    : problem_(problem),
      frames_(std::move(frames)),
      nm_(problem.numMuscles()),
      nr_(static_cast<int>(problem.reserves.size())),
      nc_(problem.numCoordinates()),
      nv_(nm_ + nr_),
      x_(std::move(x0)) {
  plain_ = problem.isPlain();
  if (plain_) return;
  const int K = static_cast<int>(frames_.size());
  A_.resize(K);
  b_.resize(K);
  row_offset_.assign(K + 1, 0);
  for (int k = 0; k < K; ++k) {
    problem.constraintSystem(problem.frames[frames_[k]], A_[k], b_[k]);
    row_offset_[k + 1] = row_offset_[k] + static_cast<int>(A_[k].rows());
  }
}

bool BlockSONlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                              Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) {
  const int K = static_cast<int>(frames_.size());
  n = K * nv_;
  if (!plain_) {
    m = row_offset_[K];
    nnz_jac_g = m * nv_;  // dense per-frame blocks
    nnz_h_lag = K * nv_;
    index_style = C_STYLE;
    return true;
  }
  m = K * nc_;
  nnz_jac_g = K * (nc_ * nm_ + nr_);  // dense moment-arm block + one entry per reserve
  nnz_h_lag = K * nv_;                // diagonal
  index_style = C_STYLE;
  return true;
}

bool BlockSONlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                                 Ipopt::Number* g_l, Ipopt::Number* g_u) {
  for (size_t k = 0; k < frames_.size(); ++k) {
    const SOFrame& fr = problem_.frames[frames_[k]];
    Ipopt::Number* xl = x_l + k * nv_;
    Ipopt::Number* xu = x_u + k * nv_;
    for (int i = 0; i < nm_; ++i) {
      xl[i] = problem_.a_min[i];
      xu[i] = problem_.a_max[i];
    }
    for (int r = 0; r < nr_; ++r) {
      xl[nm_ + r] = finiteOrIpoptInf(problem_.reserves[r].min_control);
      xu[nm_ + r] = finiteOrIpoptInf(problem_.reserves[r].max_control);
    }
    if (!plain_) {
      for (Eigen::Index j = 0; j < b_[k].size(); ++j) g_l[row_offset_[k] + j] = g_u[row_offset_[k] + j] = b_[k][j];
      continue;
    }
    // Eq. (2) with the passive part moved to the right side: A x = tau - R f_passive.
    Eigen::VectorXd rhs = fr.tau;
    if (fr.f_passive.size() == nm_) rhs -= fr.R * fr.f_passive;
    for (int j = 0; j < nc_; ++j) g_l[k * nc_ + j] = g_u[k * nc_ + j] = rhs[j];
  }
  return true;
}

bool BlockSONlp::get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool, Ipopt::Number*,
                                    Ipopt::Number*, Ipopt::Index, bool, Ipopt::Number*) {
  if (init_x)
    for (Ipopt::Index i = 0; i < n; ++i) x[i] = x_[i];
  return true;
}

bool BlockSONlp::eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& obj_value) {
  CallbackTimer timer(callback_seconds_);
  const double p = problem_.exponent;
  double f = 0;
  for (size_t k = 0; k < frames_.size(); ++k) {
    const Ipopt::Number* xk = x + k * nv_;
    for (int i = 0; i < nm_; ++i) f += (p == 2.0) ? xk[i] * xk[i] : std::pow(std::abs(xk[i]), p);  // Eq. (1)
    for (int r = 0; r < nr_; ++r) f += xk[nm_ + r] * xk[nm_ + r];
  }
  obj_value = f;
  return true;
}

bool BlockSONlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* grad_f) {
  CallbackTimer timer(callback_seconds_);
  const double p = problem_.exponent;
  for (size_t k = 0; k < frames_.size(); ++k) {
    const Ipopt::Number* xk = x + k * nv_;
    Ipopt::Number* gk = grad_f + k * nv_;
    for (int i = 0; i < nm_; ++i) {
      // d|a|^p/da = p |a|^(p-1) sign(a)
      gk[i] = (p == 2.0) ? 2.0 * xk[i] : p * std::pow(std::abs(xk[i]), p - 1.0) * (xk[i] < 0 ? -1.0 : 1.0);
    }
    for (int r = 0; r < nr_; ++r) gk[nm_ + r] = 2.0 * xk[nm_ + r];
  }
  return true;
}

bool BlockSONlp::eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) {
  CallbackTimer timer(callback_seconds_);
  if (!plain_) {
    for (size_t k = 0; k < frames_.size(); ++k) {
      Eigen::Map<Eigen::VectorXd>(g + row_offset_[k], A_[k].rows()) =
          A_[k] * Eigen::Map<const Eigen::VectorXd>(x + k * nv_, nv_);
    }
    return true;
  }
  for (size_t k = 0; k < frames_.size(); ++k) {
    const SOFrame& fr = problem_.frames[frames_[k]];
    const Ipopt::Number* xk = x + k * nv_;
    Ipopt::Number* gk = g + k * nc_;
    for (int j = 0; j < nc_; ++j) {
      double s = 0;
      for (int i = 0; i < nm_; ++i) s += fr.R(j, i) * fr.f_active[i] * xk[i];
      gk[j] = s;
    }
    for (int r = 0; r < nr_; ++r) gk[problem_.reserves[r].coordinate] += problem_.reserves[r].optimal_force * xk[nm_ + r];
  }
  return true;
}

bool BlockSONlp::eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index,
                            Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) {
  CallbackTimer timer(callback_seconds_);
  int e = 0;
  if (!plain_) {
    for (size_t k = 0; k < frames_.size(); ++k) {
      const Eigen::MatrixXd& A = A_[k];
      for (Eigen::Index j = 0; j < A.rows(); ++j) {
        for (int i = 0; i < nv_; ++i, ++e) {
          if (values) {
            values[e] = A(j, i);
          } else {
            iRow[e] = row_offset_[k] + static_cast<int>(j);
            jCol[e] = static_cast<int>(k) * nv_ + i;
          }
        }
      }
    }
    return true;
  }
  for (size_t k = 0; k < frames_.size(); ++k) {
    const int row0 = static_cast<int>(k) * nc_;
    const int col0 = static_cast<int>(k) * nv_;
    const SOFrame& fr = problem_.frames[frames_[k]];
    for (int j = 0; j < nc_; ++j) {
      for (int i = 0; i < nm_; ++i, ++e) {
        if (values) {
          values[e] = fr.R(j, i) * fr.f_active[i];  // d g_j / d a_i
        } else {
          iRow[e] = row0 + j;
          jCol[e] = col0 + i;
        }
      }
    }
    for (int r = 0; r < nr_; ++r, ++e) {
      if (values) {
        values[e] = problem_.reserves[r].optimal_force;
      } else {
        iRow[e] = row0 + problem_.reserves[r].coordinate;
        jCol[e] = col0 + nm_ + r;
      }
    }
  }
  return true;
}

bool BlockSONlp::eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index,
                        const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index* iRow, Ipopt::Index* jCol,
                        Ipopt::Number* values) {
  CallbackTimer timer(callback_seconds_);
  if (!values) {
    for (Ipopt::Index i = 0; i < n; ++i) iRow[i] = jCol[i] = i;
    return true;
  }
  // Constraints are linear: only the objective contributes, and it is separable.
  const double p = problem_.exponent;
  for (size_t k = 0; k < frames_.size(); ++k) {
    const Ipopt::Number* xk = x + k * nv_;
    Ipopt::Number* hk = values + k * nv_;
    for (int i = 0; i < nm_; ++i) {
      const double h = (p == 2.0)
                           ? 2.0
                           : p * (p - 1.0) * std::pow(std::max(std::abs(xk[i]), kHessianActivationFloor), p - 2.0);
      hk[i] = obj_factor * h;
    }
    for (int r = 0; r < nr_; ++r) hk[nm_ + r] = obj_factor * 2.0;
  }
  return true;
}

void BlockSONlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index n, const Ipopt::Number* x,
                                   const Ipopt::Number*, const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*,
                                   const Ipopt::Number*, Ipopt::Number, const Ipopt::IpoptData*,
                                   Ipopt::IpoptCalculatedQuantities*) {
  // Keep the starting point if Ipopt hands back non-finite values.
  bool finite = true;
  for (Ipopt::Index i = 0; i < n; ++i) finite = finite && std::isfinite(x[i]);
  if (finite)
    for (Ipopt::Index i = 0; i < n; ++i) x_[i] = x[i];
}

}  // namespace sinew::engine::detail

// Ipopt 3.11 times every internal task with CpuTime()/SysTime(), each a
// getrusage() system call: about 370 calls per iteration, ~4 µs each in this
// VM, i.e. more than the whole linear algebra of a 121-frame block (measured:
// 5.0 -> 2.2 ms CPU for a 1-frame solve, 0.15 -> 0.10 ms per frame for 121
// frames). libipopt calls both through the PLT, so these definitions replace
// them process-wide: "CPU time" becomes a vDSO monotonic clock (Ipopt uses it
// only for statistics and max_cpu_time) and system time reads 0.
namespace Ipopt {
double CpuTime() {
  timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}
double SysTime() { return 0.0; }
}  // namespace Ipopt
