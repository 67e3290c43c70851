// Guards the link-order trap of this stack: libSimTKmath exports its own old
// copies of SUNDIALS' N_V* functions and of Ipopt's symbols. This binary links
// SUNDIALS, Ipopt and Simbody together (SUNDIALS/Ipopt first) and runs a real
// CVODE solve and a real Ipopt solve; with the wrong order CVODE fails with
// "LS must be non-NULL".
#include <cmath>

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <SimTKcommon.h>
#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <gtest/gtest.h>

namespace {

int decay(realtype, N_Vector y, N_Vector ydot, void*) {
  NV_Ith_S(ydot, 0) = -2.0 * NV_Ith_S(y, 0);
  return 0;
}

TEST(LinkOrder, CvodeSolvesExponentialDecay) {
  SUNContext ctx;
  ASSERT_EQ(SUNContext_Create(nullptr, &ctx), 0);
  N_Vector y = N_VNew_Serial(1, ctx);
  ASSERT_NE(y, nullptr);
  NV_Ith_S(y, 0) = 1.0;
  void* mem = CVodeCreate(CV_BDF, ctx);
  ASSERT_EQ(CVodeInit(mem, decay, 0.0, y), CV_SUCCESS);
  ASSERT_EQ(CVodeSStolerances(mem, 1e-10, 1e-12), CV_SUCCESS);
  SUNMatrix A = SUNDenseMatrix(1, 1, ctx);
  SUNLinearSolver LS = SUNLinSol_Dense(y, A, ctx);
  ASSERT_EQ(CVodeSetLinearSolver(mem, LS, A), CV_SUCCESS);
  realtype t = 0;
  ASSERT_EQ(CVode(mem, 1.0, y, &t, CV_NORMAL), CV_SUCCESS);
  EXPECT_NEAR(NV_Ith_S(y, 0), std::exp(-2.0), 1e-7);
  CVodeFree(&mem);
  SUNLinSolFree(LS);
  SUNMatDestroy(A);
  N_VDestroy(y);
  SUNContext_Free(&ctx);
}

// min (x0-1)^2 + (x1-2)^2  s.t.  x0 + x1 = 1  ->  x = (0, 1)
class TinyQp : public Ipopt::TNLP {
 public:
  double x0 = 0, x1 = 0;
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac, Ipopt::Index& nnz_h,
                    IndexStyleEnum& style) override {
    n = 2; m = 1; nnz_jac = 2; nnz_h = 2; style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Ipopt::Index, Ipopt::Number* xl, Ipopt::Number* xu, Ipopt::Index,
                       Ipopt::Number* gl, Ipopt::Number* gu) override {
    xl[0] = xl[1] = -10; xu[0] = xu[1] = 10; gl[0] = gu[0] = 1;
    return true;
  }
  bool get_starting_point(Ipopt::Index, bool, Ipopt::Number* x, bool, Ipopt::Number*, Ipopt::Number*,
                          Ipopt::Index, bool, Ipopt::Number*) override {
    x[0] = x[1] = 0;
    return true;
  }
  bool eval_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number& f) override {
    f = (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
    return true;
  }
  bool eval_grad_f(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Number* g) override {
    g[0] = 2 * (x[0] - 1); g[1] = 2 * (x[1] - 2);
    return true;
  }
  bool eval_g(Ipopt::Index, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Number* g) override {
    g[0] = x[0] + x[1];
    return true;
  }
  bool eval_jac_g(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Index, Ipopt::Index, Ipopt::Index* r,
                  Ipopt::Index* c, Ipopt::Number* v) override {
    if (!v) { r[0] = 0; c[0] = 0; r[1] = 0; c[1] = 1; } else { v[0] = v[1] = 1; }
    return true;
  }
  bool eval_h(Ipopt::Index, const Ipopt::Number*, bool, Ipopt::Number sf, Ipopt::Index, const Ipopt::Number*,
              bool, Ipopt::Index, Ipopt::Index* r, Ipopt::Index* c, Ipopt::Number* v) override {
    if (!v) { r[0] = 0; c[0] = 0; r[1] = 1; c[1] = 1; } else { v[0] = v[1] = 2 * sf; }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* x, const Ipopt::Number*,
                         const Ipopt::Number*, Ipopt::Index, const Ipopt::Number*, const Ipopt::Number*,
                         Ipopt::Number, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x0 = x[0]; x1 = x[1];
  }
};

TEST(LinkOrder, IpoptSolvesQp) {
  Ipopt::SmartPtr<TinyQp> nlp = new TinyQp();
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  ASSERT_EQ(app->Initialize(), Ipopt::Solve_Succeeded);
  ASSERT_EQ(app->OptimizeTNLP(nlp), Ipopt::Solve_Succeeded);
  EXPECT_NEAR(nlp->x0, 0.0, 1e-7);
  EXPECT_NEAR(nlp->x1, 1.0, 1e-7);
}

TEST(LinkOrder, SimbodyIsLinked) {
  SimTK::Vec3 v(1, 2, 3);
  EXPECT_DOUBLE_EQ(v.norm(), std::sqrt(14.0));
}

}  // namespace
