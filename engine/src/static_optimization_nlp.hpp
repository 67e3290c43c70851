// Private: the block-diagonal Ipopt TNLP behind solveStaticOptimization.
//
// Frames f_0..f_{K-1} of one block are stacked: variables of local frame k are
// x[k·nv .. k·nv+nv) = (a_1..a_nm, u_1..u_nr), constraints g[k·nc .. k·nc+nc).
// Constraint (2) is linear in x: g_k = A_k x_k with A_k = [R_k diag(f_active,k), reserve
// columns] and right side tau_k - R_k f_passive,k, so the Jacobian is constant and
// the Hessian is diagonal (constant when p = 2).
// When the problem is not plain (SOProblem::isPlain: body-actuator columns, folds or
// equation rows), each frame's constraint system A_k x_k = b_k
// (SOProblem::constraintSystem) is precomputed and its Jacobian block is dense
// (rows_k × nv); frame k's constraints then start at row_offset_[k].
#pragma once

#include <vector>

#include <IpTNLP.hpp>

#include "sinew/engine/static_optimization.hpp"

namespace sinew::engine::detail {

class BlockSONlp : public Ipopt::TNLP {
 public:
  // frames: indices into problem.frames solved together; x0: (K·nv) starting point.
  BlockSONlp(const SOProblem& problem, std::vector<int> frames, Eigen::VectorXd x0);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* iRow, Ipopt::Index* jCol, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* iRow,
              Ipopt::Index* jCol, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData* ip_data, Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  const Eigen::VectorXd& solution() const { return x_; }  // x0 until finalize_solution ran
  double callbackSeconds() const { return callback_seconds_; }

 private:
  const SOProblem& problem_;
  std::vector<int> frames_;
  int nm_, nr_, nc_, nv_;
  bool plain_ = true;
  std::vector<Eigen::MatrixXd> A_;  // not plain: per local frame
  std::vector<Eigen::VectorXd> b_;
  std::vector<int> row_offset_;     // not plain: K + 1 entries
  Eigen::VectorXd x_;
  double callback_seconds_ = 0;
};

}  // namespace sinew::engine::detail
