#include "autodiff/implicit_gradient.h"

#include "core/error.h"
#include "solvers/state_system.h"

namespace rdfl {

namespace {

std::vector<Jet> JetPass(const ModelClass& model, const SeedPlan& plan, const Eigen::VectorXd& theta,
                         int pass) {
  std::vector<Jet> theta_jet, values(model.pattern()->nnz(), Jet(0.0));
  plan.Seed(pass, theta, &theta_jet);
  model.Transitions(theta_jet.data(), values.data());
  return values;
}

// Runs f(row, entry, jet value) over P_θ evaluated with the given pass seeded.
template <class F>
void ForEachJetEntry(const ModelClass& model, const SeedPlan& plan, const Eigen::VectorXd& theta, int pass,
                     F&& f) {
  const SparsityPattern& pat = *model.pattern();
  const std::vector<Jet> values = JetPass(model, plan, theta, pass);
  for (int i = 0; i < pat.rows; ++i)
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) f(i, e, values[e]);
}

// grad += Σ_e z_e ∂P_e/∂θ for one pass: each row's Jet summed first, then its slots
// scattered to that row's parameters.
void ContractPass(const SparsityPattern& pat, const SeedPlan& plan, int pass, const std::vector<Jet>& values,
                  const std::vector<double>& z, Eigen::VectorXd* grad) {
  for (int i = 0; i < pat.rows; ++i) {
    if (pat.row_ptr[i] == pat.row_ptr[i + 1]) continue;
    Jet row_sum(0.0);
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) row_sum += z[e] * values[e];
    plan.ForEachRowParam(i, pass, [&](int j, int slot) { (*grad)[j] += row_sum.v[slot]; });
  }
}

}  // namespace

Eigen::MatrixXd BellmanParameterJacobian(const ModelClass& model, const SeedPlan& plan,
                                         const Eigen::VectorXd& theta, const Eigen::VectorXd& V,
                                         double gamma) {
  const SparsityPattern& pat = *model.pattern();
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(pat.rows, model.num_params());
  for (int pass = 0; pass < plan.num_passes(); ++pass) {
    ForEachJetEntry(model, plan, theta, pass, [&](int i, int e, const Jet& p) {
      const double v = gamma * V[pat.col[e]];
      plan.ForEachRowParam(i, pass, [&](int j, int slot) { B(i, j) += p.v[slot] * v; });
    });
  }
  return B;
}

Eigen::MatrixXd ImplicitQJacobian(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                  const SparseLu& A_lu, const Eigen::MatrixXd& B) {
  Eigen::MatrixXd X = B;
  std::vector<double> rhs, sol;
  for (Eigen::Index j = 0; j < B.cols(); ++j) {
    const Eigen::VectorXd piB = ApplyPolicy(pi, m, B.col(j));
    rhs.assign(piB.data(), piB.data() + piB.size());
    A_lu.Solve(rhs, &sol, false);
    X.col(j) += gamma * Multiply(P, Eigen::Map<const Eigen::VectorXd>(sol.data(), sol.size()));
  }
  return X;
}

Eigen::VectorXd ReturnGradientWrtQ(const PolicyEvaluation& eval, const Eigen::VectorXd& pi, int m,
                                   double tau) {
  // The advantage Q^π(s,b) − V^π(s) as Σ_a π(a|s) (Q^π(s,b) − Q^π(s,a)), not as the
  // difference of the two: with a nearly greedy π (τ small) the greedy action's advantage
  // is ~π(a'|s)·ΔQ, far below the rounding of Q^π − V^π (ε‖Q‖), and that rounding noise was
  // the whole gradient (issue 31: relative errors of 1e46 at τ = 1e-3, test health_bound).
  Eigen::VectorXd g(pi.size());
  for (Eigen::Index i = 0; i < pi.size(); ++i) {
    const Eigen::Index s = i / m;
    double advantage = 0.0;
    for (Eigen::Index a = s * m; a < (s + 1) * m; ++a) advantage += pi[a] * (eval.Qpi[i] - eval.Qpi[a]);
    g[i] = eval.rho[s] * pi[i] * advantage / tau;
  }
  return g;
}

SoftBellmanAdjoint AdjointSolve(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                const CsrMatrix& jacobian, const Eigen::VectorXd& g,
                                const GmresOptions& linear, SystemSolver& solver, std::vector<double>* u,
                                const std::string& where) {
  const Eigen::VectorXd Ptg = MultiplyTranspose(P, g);
  const std::vector<double> rhs(Ptg.data(), Ptg.data() + Ptg.size());
  SoftBellmanAdjoint a;
  a.solve = solver.Solve(jacobian, true, rhs, linear, u, Cat(where, " (adjoint solve)"));
  a.y = g + gamma * ApplyPolicyTranspose(pi, m, Eigen::Map<const Eigen::VectorXd>(u->data(), u->size()));
  // The check in the operator's own form, Mᵀy = y − γ Πᵀ Pᵀ y: an inaccurate solve is an error.
  const Eigen::VectorXd carried = gamma * ApplyPolicyTranspose(pi, m, MultiplyTranspose(P, a.y));
  a.rhs_norm = g.cwiseAbs().maxCoeff();
  a.error = (a.y - carried - g).cwiseAbs().maxCoeff();
  a.residual = a.error / std::max(1.0, a.rhs_norm);
  if (!(a.residual <= 1e-8))
    throw NumericalError(Cat(where, ": adjoint solve is inaccurate (relative residual ", a.residual, ")"));
  a.cancelling_terms = a.y.cwiseAbs().maxCoeff() + carried.cwiseAbs().maxCoeff();
  return a;
}

void AccumulateAdjointOuter(const SparsityPattern& pat, const Eigen::VectorXd& y, const Eigen::VectorXd& V,
                            double weight, std::vector<double>* z) {
  if (static_cast<int>(z->size()) != pat.nnz()) z->assign(pat.nnz(), 0.0);
  for (int i = 0; i < pat.rows; ++i) {
    const double wy = weight * y[i];
    if (wy == 0.0) continue;
    for (int e = pat.row_ptr[i]; e < pat.row_ptr[i + 1]; ++e) (*z)[e] += wy * V[pat.col[e]];
  }
}

Eigen::VectorXd ContractTransitionDerivative(const ModelClass& model, const SeedPlan& plan,
                                             const Eigen::VectorXd& theta, const std::vector<double>& z) {
  const SparsityPattern& pat = *model.pattern();
  if (static_cast<int>(z.size()) != pat.nnz())
    throw InputError(Cat("adjoint weights have ", z.size(), " entries for a pattern of ", pat.nnz()));
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(model.num_params());
  for (int pass = 0; pass < plan.num_passes(); ++pass)
    ContractPass(pat, plan, pass, JetPass(model, plan, theta, pass), z, &grad);
  return grad;
}

TransitionJets EvaluateTransitionJets(const ModelClass& model, const SeedPlan& plan,
                                      const Eigen::VectorXd& theta) {
  TransitionJets jets(plan.num_passes());
  for (int pass = 0; pass < plan.num_passes(); ++pass) jets[pass] = JetPass(model, plan, theta, pass);
  return jets;
}

Eigen::VectorXd ContractTransitionDerivative(const ModelClass& model, const SeedPlan& plan,
                                             const TransitionJets& jets, const std::vector<double>& z) {
  const SparsityPattern& pat = *model.pattern();
  if (static_cast<int>(z.size()) != pat.nnz())
    throw InputError(Cat("adjoint weights have ", z.size(), " entries for a pattern of ", pat.nnz()));
  if (static_cast<int>(jets.size()) != plan.num_passes())
    throw InputError(
        Cat("transition Jets hold ", jets.size(), " passes; the seed plan has ", plan.num_passes()));
  Eigen::VectorXd grad = Eigen::VectorXd::Zero(model.num_params());
  for (int pass = 0; pass < plan.num_passes(); ++pass) ContractPass(pat, plan, pass, jets[pass], z, &grad);
  return grad;
}

double ImplicitIdentityResidual(const TransitionsD& P, const Eigen::VectorXd& pi, int m, double gamma,
                                const Eigen::MatrixXd& X, const Eigen::MatrixXd& B) {
  double worst = 0.0;
  const double scale = std::max(1.0, B.cwiseAbs().maxCoeff());
  for (Eigen::Index j = 0; j < X.cols(); ++j) {
    const Eigen::VectorXd MX = X.col(j) - gamma * Multiply(P, ApplyPolicy(pi, m, X.col(j)));
    worst = std::max(worst, (MX - B.col(j)).cwiseAbs().maxCoeff() / scale);
  }
  return worst;
}

}  // namespace rdfl
