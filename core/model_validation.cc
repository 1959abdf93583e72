#include "core/model_validation.h"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "core/error.h"
#include "core/registry.h"
#include "core/rng.h"
#include "core/vjp_check.h"

namespace rdfl {

namespace {

// Guard entries after the nnz values: a model that writes past the end of its pattern
// overwrites them.
constexpr int kGuard = 16;

// A NaN with a payload no arithmetic produces, so "never written" is told apart from
// "computed as NaN".
double Sentinel() {
  const std::uint64_t bits = 0x7ff8dead5e7f1a9bULL;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}
bool IsSentinel(double v) {
  const double s = Sentinel();
  return std::memcmp(&v, &s, sizeof v) == 0;
}

std::string RowName(int row, int num_actions) {
  return Cat("s=", row / num_actions, ", a=", row % num_actions);
}

int RowOf(const SparsityPattern& pat, int entry) {
  int row = 0;
  while (row + 1 < static_cast<int>(pat.row_ptr.size()) && pat.row_ptr[row + 1] <= entry) ++row;
  return row;
}

std::string FormatTheta(const Eigen::VectorXd& theta) {
  std::string out = "(";
  for (int j = 0; j < std::min<int>(theta.size(), 6); ++j) out += Cat(j ? ", " : "", theta[j]);
  return out + (theta.size() > 6 ? ", …)" : ")");
}

// θ to try: the default, the corners of the box and eight fixed pseudo-random points.
// Infinite bounds are replaced by default ± 1.
std::vector<std::pair<std::string, Eigen::VectorXd>> TrialThetas(const ModelClass& model) {
  const Eigen::VectorXd d = model.default_theta();
  Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (int j = 0; j < d.size(); ++j) {
    if (!std::isfinite(lo[j])) lo[j] = d[j] - 1.0;
    if (!std::isfinite(hi[j])) hi[j] = d[j] + 1.0;
  }
  std::vector<std::pair<std::string, Eigen::VectorXd>> out = {{"the default θ", d},
                                                              {"the lower bounds", lo},
                                                              {"the upper bounds", hi},
                                                              {"the middle of the bounds", 0.5 * (lo + hi)}};
  // Every corner of the box for models with few parameters: a sparsity pattern computed
  // from two corners only misses the others (the mixed corners are where it breaks).
  if (d.size() <= 10)
    for (int mask = 1; mask + 1 < (1 << d.size()); ++mask) {
      Eigen::VectorXd c(d.size());
      for (int j = 0; j < d.size(); ++j) c[j] = (mask >> j) & 1 ? hi[j] : lo[j];
      out.emplace_back(Cat("the corner #", mask, " of the bounds"), c);
    }
  Rng rng(0x7a11d);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 8; ++k) {
    Eigen::VectorXd t(d.size());
    for (int j = 0; j < d.size(); ++j) t[j] = lo[j] + u(rng) * (hi[j] - lo[j]);
    out.emplace_back(Cat("a random θ in the bounds #", k + 1), t);
  }
  return out;
}

void CheckSizes(const ModelClass& model, const std::string& what) {
  const int p = model.num_params();
  if (p < 1) throw InputError(Cat(what, ": num_params() is ", p, "; a model needs at least one parameter"));
  const auto check = [&](const char* name, long long got) {
    if (got != p) throw InputError(Cat(what, ": ", name, " has ", got, " entries but num_params() is ", p));
  };
  check("lower_bounds()", model.lower_bounds().size());
  check("upper_bounds()", model.upper_bounds().size());
  check("default_theta()", model.default_theta().size());
  check("param_names()", static_cast<long long>(model.param_names().size()));
  const Eigen::VectorXd lo = model.lower_bounds(), hi = model.upper_bounds();
  for (int j = 0; j < p; ++j)
    if (!(lo[j] <= hi[j]))
      throw InputError(Cat(what, ": parameter ", j, " has lower bound ", lo[j], " > upper bound ", hi[j]));
  model.CheckTheta(model.default_theta(), Cat(what, ": default_theta()"));
  const auto pattern = model.pattern();
  if (!pattern) throw InputError(Cat(what, ": pattern() returned nullptr"));
  pattern->Validate(Cat(what, " pattern"));
  if (const RowDependence* deps = model.row_dependence()) {
    if (static_cast<int>(deps->row_ptr.size()) != pattern->rows + 1 || deps->row_ptr.front() != 0 ||
        deps->row_ptr.back() != static_cast<int>(deps->param.size()))
      throw InputError(Cat(what, ": row_dependence().row_ptr must have rows + 1 = ", pattern->rows + 1,
                           " entries from 0 to param.size()"));
    for (int j : deps->param)
      if (j < 0 || j >= p)
        throw InputError(Cat(what, ": row_dependence() names parameter ", j, " outside [0, ", p, ")"));
  }
}

// Runs one evaluation; a NumericalError it raises (e.g. an entry outside the pattern,
// core/transition_writer.h) keeps its type and gains the θ it was raised at.
template <class F>
void WithContext(const std::string& at, F&& evaluate) {
  try {
    evaluate();
  } catch (const NumericalError& e) {
    throw NumericalError(Cat(at, ": ", e.what()));
  }
}

}  // namespace

void ValidateModelClass(const ModelClass& model, const Problem& problem, const std::string& what,
                        bool require_filled) {
  CheckSizes(model, what);
  const int num_actions = problem.num_actions;
  const auto pattern = model.pattern();
  const int nnz = pattern->nnz();
  // Whether each entry was non-zero (in value, or in a derivative) at some θ tried: an
  // entry that never is was written by Clear() alone — a "stay" branch the model forgot
  // is a pattern entry it never fills, and its mass would silently terminate.
  // Only rows that lose mass at some θ tried count: a row that always sums to one has all
  // its mass somewhere, and an entry that stays 0 in it is a generous pattern (Python's
  // pattern=, the toy's box), not a lost branch.
  std::vector<char> filled(nnz, 0), deficit(pattern->rows, 0);
  const bool seed_jets = !model.has_vector_jacobian_product();
  const auto trials = TrialThetas(model);  // [1], [2]: the box's lower and upper ends, for the search below
  for (const auto& [label, theta] : trials) {
    const std::string at = Cat(what, " at ", label, " ", FormatTheta(theta));
    std::vector<double> values(nnz + kGuard, Sentinel());
    WithContext(at, [&] { model.Transitions(theta.data(), values.data()); });
    for (int g = nnz; g < nnz + kGuard; ++g)
      if (!IsSentinel(values[g]))
        throw InputError(
            Cat(at, ": Transitions wrote past the ", nnz, " entries of its pattern (wrong sizes?)"));
    for (int e = 0; e < nnz; ++e)
      if (IsSentinel(values[e]))
        throw InputError(Cat(at, ": P(s'=", pattern->col[e], " | ", RowName(RowOf(*pattern, e), num_actions),
                             ") was never written (every pattern entry must be filled, zeros included)"));
    TransitionsD P{pattern, std::vector<double>(values.begin(), values.begin() + nnz)};
    for (int row = 0; row < pattern->rows; ++row) {
      double sum = 0.0;
      for (int e = pattern->row_ptr[row]; e < pattern->row_ptr[row + 1]; ++e) sum += values[e];
      if (sum < 1.0 - 1e-9) deficit[row] = 1;
    }
    try {
      ValidateTransitions(P, num_actions, at);
      CheckTermination(P, problem.termination, num_actions, at);
    } catch (const NumericalError& e) {
      throw InputError(e.what());  // the plugin's model is wrong: the author's to fix
    }
    // The Jet overload must compute the same values (the template is written once, but
    // a branch or a cast on the Jet path can diverge).
    std::vector<Jet> jtheta(theta.size()), jvalues(nnz + kGuard, Jet(Sentinel()));
    // The first parameters seeded (a Jet carries kJetStride derivatives), so that an entry
    // that is 0 here but moves with θ counts as filled; not for a model class by VJP, which
    // may have no forward derivatives (Python's vjp= alone): there a value decides.
    for (int j = 0; j < theta.size(); ++j)
      jtheta[j] = j < kJetStride && seed_jets ? Jet(theta[j], j) : Jet(theta[j]);
    WithContext(Cat(at, " (Jet)"), [&] { model.Transitions(jtheta.data(), jvalues.data()); });
    for (int g = nnz; g < nnz + kGuard; ++g)
      if (!IsSentinel(jvalues[g].a))
        throw InputError(Cat(at, ": the Jet Transitions wrote past the ", nnz, " entries of its pattern"));
    for (int e = 0; e < nnz; ++e) {
      const double v = jvalues[e].a;
      if (!(std::abs(v - values[e]) <= 1e-12 * std::max(1.0, std::abs(values[e]))))
        throw InputError(Cat(at, ": the Jet and double evaluations disagree at P(s'=", pattern->col[e], " | ",
                             RowName(RowOf(*pattern, e), num_actions), "): ", v, " vs ", values[e]));
      if (values[e] != 0.0 || !jvalues[e].v.isZero()) filled[e] = 1;
    }
  }
  // A model class by VJP: its reverse mode against central differences of Transitions
  // along a few random directions at the default θ (2 evaluations per direction).
  if (model.has_vector_jacobian_product())
    WithContext(Cat(what, " (vector-Jacobian product)"), [&] {
      CheckVectorJacobianProduct(model, model.default_theta(), 3, 0x5eed, Cat(what, " at default theta"));
    });
  if (!require_filled) return;
  auto suspects = [&] {
    std::vector<int> out;
    for (int e = 0; e < nnz; ++e)
      if (!filled[e] && deficit[RowOf(*pattern, e)]) out.push_back(e);
    return out;
  };
  std::vector<int> unfilled = suspects();
  if (unfilled.empty()) return;
  // Before refusing, look harder: an entry may be reached only in a narrow window of θ (the
  // toy's last node of a row, for c in (5, 5.5) of [0.5, 6]) that the trials above missed.
  // kSearchThetas more points, evenly spaced for one parameter, uniform in the box otherwise,
  // evaluated with Jets (value or derivative non-zero counts as filled).
  constexpr int kSearchThetas = 512;
  const Eigen::VectorXd& lo = trials[1].second;
  const Eigen::VectorXd& hi = trials[2].second;
  Rng rng(0xf111ed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Jet> jtheta(lo.size()), jvalues(nnz);
  for (int k = 0; k < kSearchThetas && !unfilled.empty(); ++k) {
    for (int j = 0; j < lo.size(); ++j) {
      const double t = lo.size() == 1 ? (k + 0.5) / kSearchThetas : u(rng);
      jtheta[j] = j < kJetStride && seed_jets ? Jet(lo[j] + t * (hi[j] - lo[j]), j)
                                              : Jet(lo[j] + t * (hi[j] - lo[j]));
    }
    WithContext(Cat(what, " (searching θ for never-filled entries)"),
                [&] { model.Transitions(jtheta.data(), jvalues.data()); });
    for (int e : unfilled)
      if (jvalues[e].a != 0.0 || !jvalues[e].v.isZero()) filled[e] = 1;
    unfilled = suspects();
  }
  if (!unfilled.empty()) {
    const int e = unfilled.front();
    throw InputError(
        Cat(what, ": P(s'=", pattern->col[e], " | ", RowName(RowOf(*pattern, e), num_actions),
            ") is in pattern() but the model never fills it (0, with zero derivative, at every one of ",
            trials.size() + kSearchThetas,
            " θ tried) while its row loses mass: a forgotten branch of the dynamics? pattern() holds"
            " only entries P_θ can reach, and every one must be written"));
  }
}

void ValidateDomainModel(const Domain& domain, const std::string& name, bool require_filled) {
  if (!domain.model().pattern())
    throw InputError(Cat("domain '", name, "': the model's pattern() returned nullptr"));
  ValidateDomain(domain, name);
  ValidateModelClass(domain.model(), domain.problem(), Cat("domain '", name, "' model"), require_filled);
}

}  // namespace rdfl
