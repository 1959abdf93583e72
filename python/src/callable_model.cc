#include "callable_model.h"

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "arrays.h"
#include "core/error.h"
#include "core/memory_budget.h"
#include "core/model_validation.h"
#include "domains/common/mle.h"
#include "domains/file/file_domain.h"
#include "py_domain.h"
#include "stop_on_signal.h"
#include "tabular_domain.h"

namespace py = pybind11;

namespace rdfl::python {

namespace {

std::string TypeName(py::handle value) {
  return py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
}

std::string ThetaText(const Eigen::VectorXd& theta) {
  std::string out = "[";
  for (Eigen::Index j = 0; j < std::min<Eigen::Index>(theta.size(), 6); ++j)
    out += Cat(j ? ", " : "", theta[j]);
  return out + (theta.size() > 6 ? ", ...]" : "]");
}

// A matrix returned by a callable or given as pattern=, checked for its shape and values.
MatrixMarket SizedMatrix(py::handle value, const std::string& name, int rows, int cols) {
  MatrixMarket mm = MatrixArg(value, name);
  if (mm.rows != rows || mm.cols != cols)
    throw InputError(Cat(name, ": expected a ", rows, " x ", cols, " matrix (n*m x n) (got ", mm.rows, " x ",
                         mm.cols, ")"));
  for (const auto& t : mm.entries)
    if (!std::isfinite(t.value()))
      throw InputError(Cat(name, ": entry (", t.row(), ", ", t.col(), ") is ", t.value(), " (not finite)"));
  return mm;
}

// jacobian(θ) as p matrices: a list/tuple of p (n*m) x n arrays or sparse matrices, or a
// (p, n*m, n) float64 array.
std::vector<MatrixMarket> JacobianMatrices(const py::object& result, const std::string& name, int p, int rows,
                                           int cols) {
  if (py::isinstance<py::str>(result) || !py::isinstance<py::sequence>(result))
    throw InputError(Cat(name, ": expected a list of ", p, " matrices dP/dtheta_j or a (", p, ", ", rows,
                         ", ", cols, ") array (got ", TypeName(result), ")"));
  const auto list = py::reinterpret_borrow<py::sequence>(result);
  if (static_cast<int>(list.size()) != p)
    throw InputError(
        Cat(name, ": expected p = ", p, " matrices dP/dtheta_j, one per parameter (got ", list.size(), ")"));
  std::vector<MatrixMarket> out;
  for (int j = 0; j < p; ++j) out.push_back(SizedMatrix(list[j], Cat(name, "[", j, "]"), rows, cols));
  return out;
}

// The bytes one value of ∂P/∂θ costs on the jacobian= path, measured (peak RSS growth,
// python/tools/jacobian_memory.py 20000: 85 at p = 20 000, nnz = 36): the triplets of a
// returned matrix, its values on the pattern, the cache, and the caller's own matrices.
constexpr double kJacobianBytesPerValue = 85.0;

class CallableModel final : public ModelClass {
 public:
  CallableModel(py::object model, py::object jacobian, py::object vjp, Eigen::VectorXd theta0,
                Eigen::VectorXd lower, Eigen::VectorXd upper, std::vector<std::string> names, int rows,
                int cols, py::handle pattern, double memory_budget)
      : model_(std::move(model)),
        jacobian_(std::move(jacobian)),
        vjp_(std::move(vjp)),
        theta0_(std::move(theta0)),
        lower_(std::move(lower)),
        upper_(std::move(upper)),
        names_(std::move(names)),
        rows_(rows),
        cols_(cols) {
    const int p = static_cast<int>(theta0_.size());
    const MatrixMarket P0 =
        SizedMatrix(Call(model_, theta0_, "model(theta0)"), "model(theta0)", rows_, cols_);
    std::vector<std::vector<int>> union_rows(rows_);
    const auto add = [&](const MatrixMarket& mm) {
      for (const auto& t : mm.entries) union_rows[t.row()].push_back(t.col());
    };
    add(P0);
    if (!pattern.is_none()) add(SizedMatrix(pattern, "pattern", rows_, cols_));
    if (!jacobian_.is_none()) {
      // p × nnz values of ∂P/∂θ are held at once: refused before jacobian is first called
      // when they cannot fit (nnz of model(θ0) and pattern=, a lower bound of the final one).
      const double nnz = SparsityPattern::FromRows(cols_, union_rows).nnz();
      RefuseIfItCannotFit(
          "jacobian=", kJacobianBytesPerValue * p * nnz,
          Cat("p x nnz = ", p, " x ", nnz, " values of dP/dtheta, about ", kJacobianBytesPerValue,
              " bytes each"),
          "give vjp= instead (a callable (theta, z) -> z' dP/dtheta, for any p; docs/python.md)",
          memory_budget);
      const auto J0 =
          JacobianMatrices(Call(jacobian_, theta0_, "jacobian(theta0)"), "jacobian(theta0)", p, rows_, cols_);
      for (const auto& J : J0) add(J);
    }
    pattern_ =
        std::make_shared<const SparsityPattern>(SparsityPattern::FromRows(cols_, std::move(union_rows)));
  }

  // The callables are Python objects: released with the GIL held, whichever thread drops
  // the last reference to the domain.
  ~CallableModel() override {
    py::gil_scoped_acquire gil;
    model_ = py::object();
    jacobian_ = py::object();
    vjp_ = py::object();
  }

  int num_params() const override { return static_cast<int>(theta0_.size()); }
  std::vector<std::string> param_names() const override {
    return names_.empty() ? ModelClass::param_names() : names_;
  }
  Eigen::VectorXd lower_bounds() const override { return lower_; }
  Eigen::VectorXd upper_bounds() const override { return upper_; }
  Eigen::VectorXd default_theta() const override { return theta0_; }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

  // jacobian(θ0) against central differences of model, step ∛ε·max(1, |θ_j|) (Drake's
  // choice): their error is O(h²) ≈ 1e-10 for a smooth model, far below a real mistake.
  // Called after the plugin checks, so that a bad P_θ is reported as such first.
  void CheckJacobianAgainstDifferences() const {
    if (jacobian_.is_none()) return;  // vjp= alone: the validator checks it along random directions
    const auto J_ptr = Derivatives(theta0_);
    const auto& J = *J_ptr;
    const double h0 = std::cbrt(std::numeric_limits<double>::epsilon());
    for (int j = 0; j < num_params(); ++j) {
      const double h = h0 * std::max(1.0, std::abs(theta0_[j]));
      Eigen::VectorXd plus = theta0_, minus = theta0_;
      plus[j] += h;
      minus[j] -= h;
      const std::vector<double> P_plus = Values(plus), P_minus = Values(minus);
      for (int e = 0; e < pattern_->nnz(); ++e) {
        const double fd = (P_plus[e] - P_minus[e]) / (2 * h);
        if (std::abs(fd - J[j][e]) > 1e-5 * (1.0 + std::abs(fd))) {
          int row = 0;
          while (pattern_->row_ptr[row + 1] <= e) ++row;
          throw InputError(Cat("jacobian(theta0)[", j, "]: entry (", row, ", ", pattern_->col[e], ") is ",
                               J[j][e], " but central differences of model give ", fd,
                               " (is jacobian the derivative of model?)"));
        }
      }
    }
  }

  void Transitions(const double* theta, double* values) const override {
    const Eigen::VectorXd th = Eigen::Map<const Eigen::VectorXd>(theta, num_params());
    py::gil_scoped_acquire gil;
    const std::vector<double> P = Values(th);
    std::copy(P.begin(), P.end(), values);
  }

  // Only the seeded parameters (a pass seeds at most kJetStride of them) are visited: a
  // pass costs O(8 nnz), not O(p nnz) (the unseeded ones add exact zeros).
  void Transitions(const Jet* theta, Jet* values) const override {
    const int p = num_params(), nnz = pattern_->nnz();
    Eigen::VectorXd th(p);
    std::vector<int> seeded;
    for (int j = 0; j < p; ++j) {
      th[j] = theta[j].a;
      if ((theta[j].v.array() != 0.0).any()) seeded.push_back(j);
    }
    if (jacobian_.is_none() && !seeded.empty())
      throw InputError(
          "model= with vjp= only has no forward derivatives (Jets), which grad_mode='unroll', gradcheck's "
          "unrolled comparison and export's dP files need; give jacobian= too for those");
    py::gil_scoped_acquire gil;
    const std::vector<double> P = Values(th);
    for (int e = 0; e < nnz; ++e) values[e] = Jet(P[e]);
    if (seeded.empty()) return;
    const auto dP = Derivatives(th);
    for (int e = 0; e < nnz; ++e)
      for (int j : seeded)
        if ((*dP)[j][e] != 0.0) values[e].v += (*dP)[j][e] * theta[j].v;
  }

  bool has_vector_jacobian_product() const override { return !vjp_.is_none(); }

  // vjp(θ, z) with z = ∂J/∂P as a SciPy CSR matrix on the pattern ((n·m) × n; z.data in
  // pattern order), returning p values.
  void VectorJacobianProduct(const double* theta, const double* z, double* grad) const override {
    const int p = num_params(), nnz = pattern_->nnz();
    const Eigen::VectorXd th = Eigen::Map<const Eigen::VectorXd>(theta, p);
    py::gil_scoped_acquire gil;
    const std::string name = Cat("vjp(theta = ", ThetaText(th), ", z)");
    py::array_t<double> data(nnz);
    std::copy(z, z + nnz, data.mutable_data());
    const py::array_t<int> indices(static_cast<py::ssize_t>(nnz), pattern_->col.data());
    const py::array_t<int> indptr(static_cast<py::ssize_t>(pattern_->row_ptr.size()),
                                  pattern_->row_ptr.data());
    const py::object csr = py::module_::import("scipy.sparse")
                               .attr("csr_matrix")(py::make_tuple(data, indices, indptr),
                                                   py::arg("shape") = py::make_tuple(rows_, cols_));
    py::array_t<double> arg(p);
    std::copy(th.data(), th.data() + p, arg.mutable_data());
    const py::object result = CallAgainAfterStop([&] { return vjp_(arg, csr); });  // again after a Ctrl-C
    if (result.is_none())
      throw InputError(Cat(name, ": returned None (expected ", p, " values z' dP/dtheta)"));
    const Eigen::VectorXd g = VectorArg(result, name, p);
    for (int j = 0; j < p; ++j)
      if (!std::isfinite(g[j])) throw InputError(Cat(name, ": entry ", j, " is ", g[j], " (not finite)"));
    std::copy(g.data(), g.data() + p, grad);
  }

 private:
  // f(θ) with θ as a fresh float64 array (the callable may keep or change it).
  static py::object Call(const py::object& f, const Eigen::VectorXd& theta, const std::string& what) {
    const py::object result = CallAgainAfterStop([&] {  // the same θ again after a Ctrl-C
      py::array_t<double> arg(theta.size());
      std::copy(theta.data(), theta.data() + theta.size(), arg.mutable_data());
      return f(arg);
    });
    if (result.is_none()) throw InputError(Cat(what, ": returned None (expected a matrix)"));
    return result;
  }

  // A returned matrix on the fixed pattern; a non-zero outside it is refused.
  std::vector<double> OnPattern(const MatrixMarket& mm, const std::string& name) const {
    std::vector<double> out(pattern_->nnz(), 0.0);
    for (const auto& t : mm.entries) {
      const int e = pattern_->FindOrMinusOne(t.row(), t.col());
      if (e < 0) {
        if (t.value() == 0.0) continue;
        throw InputError(
            Cat(name, ": a non-zero (", t.value(), ") at row ", t.row(), ", column ", t.col(),
                ", outside the sparsity pattern fixed when the domain was built (the non-zeros of "
                "model(theta0) and jacobian(theta0); give pattern= to widen it)"));
      }
      out[e] += t.value();
    }
    return out;
  }

  // Returned by value: a callable is Python code, during which the interpreter may run
  // another engine thread that replaces the cache; the cache itself is only read and
  // written while this thread holds the GIL between Python calls.
  std::vector<double> Values(const Eigen::VectorXd& theta) const {
    if (values_at_.size() == theta.size() && values_at_ == theta) return values_;
    const std::string name = Cat("model(theta = ", ThetaText(theta), ")");
    std::vector<double> P = OnPattern(SizedMatrix(Call(model_, theta, name), name, rows_, cols_), name);
    values_ = P;
    values_at_ = theta;
    return P;
  }

  // Shared, not copied: a Jet pass reads 8 of its p rows.
  std::shared_ptr<const std::vector<std::vector<double>>> Derivatives(const Eigen::VectorXd& theta) const {
    if (derivatives_at_.size() == theta.size() && derivatives_at_ == theta) return derivatives_;
    const std::string name = Cat("jacobian(theta = ", ThetaText(theta), ")");
    const auto J = JacobianMatrices(Call(jacobian_, theta, name), name, num_params(), rows_, cols_);
    auto dP = std::make_shared<std::vector<std::vector<double>>>();
    for (int j = 0; j < num_params(); ++j) dP->push_back(OnPattern(J[j], Cat(name, "[", j, "]")));
    derivatives_ = dP;
    derivatives_at_ = theta;
    return dP;
  }

  py::object model_, jacobian_, vjp_;
  Eigen::VectorXd theta0_, lower_, upper_;
  std::vector<std::string> names_;
  int rows_ = 0, cols_ = 0;
  std::shared_ptr<const SparsityPattern> pattern_;
  // The last θ each callable was called at, and its result (guarded by the GIL).
  mutable Eigen::VectorXd values_at_, derivatives_at_;
  mutable std::vector<double> values_;
  mutable std::shared_ptr<const std::vector<std::vector<double>>> derivatives_;
};

// The file domain's MDP (P*, rewards, d0, γ, τ, validated by FileDomain itself, with P* as
// its one kernel) and the callable model class.
class CallableModelDomain final : public Domain {
 public:
  CallableModelDomain(std::unique_ptr<FileDomain> arrays, std::unique_ptr<CallableModel> model)
      : arrays_(std::move(arrays)), model_(std::move(model)) {}
  const Problem& problem() const override { return arrays_->problem(); }
  const ModelClass& model() const override { return *model_; }
  const TransitionsD& true_transitions() const override { return arrays_->true_transitions(); }

  // Count MLE with the exact expected counts of P* under uniform (s, a), as the file
  // domain does, on the entries the model's pattern has.
  Eigen::VectorXd FitMle(std::uint64_t seed) const override {
    const SparsityPattern& pat = *model_->pattern();
    const TransitionsD& truth = true_transitions();
    std::vector<double> counts(pat.nnz(), 0.0);
    for (int row = 0; row < pat.rows; ++row)
      for (int e = truth.pattern->row_ptr[row]; e < truth.pattern->row_ptr[row + 1]; ++e) {
        const int f = pat.FindOrMinusOne(row, truth.pattern->col[e]);
        if (f >= 0) counts[f] += truth.values[e];
      }
    AdamOptions adam;
    adam.iterations = 300;
    adam.learning_rate = 0.05;
    return FitCountsMle(*model_, counts, adam, seed);
  }

 private:
  std::unique_ptr<FileDomain> arrays_;
  std::unique_ptr<CallableModel> model_;
};

Eigen::VectorXd BoundArg(py::handle value, const std::string& name, Eigen::Index p, double fill) {
  if (value.is_none()) return Eigen::VectorXd::Constant(p, fill);
  if (PyFloat_Check(value.ptr()) || PyLong_Check(value.ptr()))
    return Eigen::VectorXd::Constant(p, value.cast<double>());
  return VectorArg(value, name, p);
}

std::shared_ptr<PyDomain> MakeCallableModelDomain(py::handle P_true, py::handle rewards, py::handle d0,
                                                  double gamma, double tau, py::object model,
                                                  py::object jacobian, py::object vjp, py::handle theta0,
                                                  py::handle lower, py::handle upper, py::handle pattern,
                                                  py::handle param_names, py::handle terminates,
                                                  py::handle memory_budget) {
  if (!PyCallable_Check(model.ptr()))
    throw InputError(Cat("model: expected a callable theta -> P_theta (got ", TypeName(model), ")"));
  if (jacobian.is_none() && vjp.is_none())
    throw InputError(
        "jacobian or vjp: one is required with model= (jacobian: a callable theta -> [dP/dtheta_j]; vjp: a "
        "callable (theta, z) -> z' dP/dtheta); rdfl's gradients are exact, so it does not differentiate "
        "model by finite differences");
  if (!jacobian.is_none() && !PyCallable_Check(jacobian.ptr()))
    throw InputError(
        Cat("jacobian: expected a callable theta -> [dP/dtheta_j] (got ", TypeName(jacobian), ")"));
  if (!vjp.is_none() && !PyCallable_Check(vjp.ptr()))
    throw InputError(Cat("vjp: expected a callable (theta, z) -> z' dP/dtheta (got ", TypeName(vjp), ")"));
  const double budget = memory_budget.is_none() ? AvailableMemoryBytes() : memory_budget.cast<double>();
  if (theta0.is_none()) throw InputError("theta0: required with model= (the default theta; it fixes p)");
  const Eigen::VectorXd th0 = VectorArg(theta0, "theta0");
  const Eigen::Index p = th0.size();
  if (p < 1) throw InputError("theta0: give at least one parameter");
  const Eigen::VectorXd lo = BoundArg(lower, "lower", p, -std::numeric_limits<double>::infinity());
  const Eigen::VectorXd hi = BoundArg(upper, "upper", p, std::numeric_limits<double>::infinity());
  for (Eigen::Index j = 0; j < p; ++j) {
    if (std::isnan(lo[j]) || std::isnan(hi[j]) || !(lo[j] < hi[j]))
      throw InputError(Cat("lower, upper: need lower[j] < upper[j] (j = ", j, ": ", lo[j], ", ", hi[j], ")"));
    if (!std::isfinite(th0[j]) || th0[j] < lo[j] || th0[j] > hi[j])
      throw InputError(Cat("theta0[", j, "] = ", th0[j], " is not inside [", lo[j], ", ", hi[j], "]"));
  }
  std::vector<std::string> names;
  if (!param_names.is_none()) {
    names = param_names.cast<std::vector<std::string>>();
    if (static_cast<Eigen::Index>(names.size()) != p)
      throw InputError(Cat("param_names: expected ", p, " names (got ", names.size(), ")"));
  }
  FileDomainInput in = TabularMdpInput(P_true, rewards, d0, gamma, tau, terminates);
  const int rows = in.P_true.matrix.rows, n = in.P_true.matrix.cols;
  in.kernels.push_back({"P_true", in.P_true.matrix});
  auto arrays = std::make_unique<FileDomain>(in);
  auto m =
      std::make_unique<CallableModel>(model, jacobian, vjp, th0, lo, hi, names, rows, n, pattern, budget);
  const CallableModel& model_class = *m;
  auto d = std::make_shared<PyDomain>();
  d->domain = std::make_unique<CallableModelDomain>(std::move(arrays), std::move(m));
  d->name = "tabular";
  // pattern= names entries P_θ may also use: some may stay empty at every θ tried.
  ValidateDomainModel(*d->domain, d->name, /*require_filled=*/pattern.is_none());
  model_class.CheckJacobianAgainstDifferences();
  return d;
}

}  // namespace

void BindCallableModelDomain(py::module_& m) {
  m.def("callable_model_domain", &MakeCallableModelDomain, py::arg("P_true"), py::arg("rewards"),
        py::arg("d0"), py::arg("gamma"), py::arg("tau"), py::arg("model"), py::arg("jacobian"),
        py::arg("vjp"), py::arg("theta0"), py::arg("lower"), py::arg("upper"), py::arg("pattern"),
        py::arg("param_names"), py::arg("terminates"), py::arg("memory_budget") = py::none());
}

}  // namespace rdfl::python
