// Test plugins, one shared library per RDFL_FIXTURE value (test/CMakeLists.txt), each
// exercising one way a plugin can be wrong (test/plugin_loader_test.cc):
//   bad_version  the entry point reports another plugin API version
//   no_entry     no rdfl_plugin_info symbol at all
//   duplicate    registers "toy", a built-in name
//   throws       its registration function throws
//   bad_models   registers tiny domains whose models break one rule each, and
//                "tiny-fails-on-rank" whose MLE fit throws a NumericalError on the MPI
//                rank named by RDFL_FIXTURE_FAIL_RANK (test/mpi_sweep_test.cc), and
//                "zero-gradient", whose Jet code computes in double (values right,
//                every θ-gradient 0: training must say it learned nothing,
//                test/cli_conventions_test.cc)
//                Issue 31's slips: "bad-deficit" (rows sum to one except s=1, a=1, which
//                sums to 0.9, and no termination declared), "bad-never-filled" (its
//                "stay" entry P(s'=1 | s=1, a=1) is cleared but never given mass;
//                termination declared, so only the never-filled check can catch it),
//                "tiny-three-bases" (K = 3, no defaults() override) and
//                "tiny-three-bases-partial" (K = 3, defaults() sets restarts only)
//   throwing     tiny domains whose factory, FitMle or SimulatedReturn throw a
//                NumericalError or another exception (the errors name the plugin)
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "core/domain.h"
#include "core/error.h"
#include "core/plugin_api.h"

namespace {

using namespace rdfl;

// How the "bad-*" model breaks its last row (s=1, a=1).
enum class Flaw {
  kNone,
  kNegative,
  kRowSum,
  kNaN,
  kUnwritten,
  kOverflow,
  kSizes,
  kFailsOnRank,
  kOutsidePattern,  // writes P(s'=1 | s=1, a=1), which its pattern lacks
  kFitThrows,
  kFitThrowsNumerical,  // FitMle throws std::runtime_error / NumericalError
  kSimulateThrows,      // SimulatedReturn throws std::logic_error
  kCastsToDouble,       // the Jet overload drops θ's derivative part
  kUndeclaredDeficit,   // rows sum to one but s=1, a=1 (0.9); no termination declared
  kNeverFilled,         // s=1, a=1 never gets mass at s'=1 (a forgotten "stay" branch)
  kThreeBases,          // K = 3 reward bases, defaults() not overridden
  kThreeBasesPartial,   // K = 3, defaults() overridden with restarts only
};

// The flaws whose rows are meant to sum to one: P_θ(s' | s, a) = 0.5 ± θ·0.1.
bool Stochastic(Flaw flaw) { return flaw == Flaw::kUndeclaredDeficit || flaw == Flaw::kNeverFilled; }

// Two states, two actions, every row dense; P_θ(s' | s, a) = 0.4 ± θ·0.1.
class TinyModel final : public ModelClass {
 public:
  RDFL_MODEL_CLASS_SCALARS()
  explicit TinyModel(Flaw flaw) : flaw_(flaw) {
    std::vector<std::vector<int>> rows{{0, 1}, {0, 1}, {0, 1}, {0, 1}};
    if (flaw == Flaw::kOutsidePattern) rows[3] = {0};
    pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(2, std::move(rows)));
  }
  int num_params() const override { return 1; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  Eigen::VectorXd default_theta() const override {
    return Eigen::VectorXd::Constant(flaw_ == Flaw::kSizes ? 2 : 1, 0.2);
  }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  Flaw flaw_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

template <class T>
void TinyModel::TransitionsT(const T* theta, TransitionWriter<T>& out) const {
  if (Stochastic(flaw_)) {
    out.Clear();
    for (int row = 0; row < 4; ++row)
      for (int next = 0; next < 2; ++next) {
        if (flaw_ == Flaw::kNeverFilled && row == 3 && next == 1) continue;  // the forgotten branch
        out.Add(row, next, 0.5 + (next ? 0.1 : -0.1) * theta[0]);
      }
    if (flaw_ == Flaw::kUndeclaredDeficit) out.At(3, 1) -= T(0.1);
    return;
  }
  for (int row = 0; row < 4; ++row)
    for (int next = 0; next < 2; ++next) {
      if (flaw_ == Flaw::kUnwritten && row == 3 && next == 1) continue;
      // kOutsidePattern: (3, 1) is written as if it were in the pattern; out.At refuses it.
      if constexpr (std::is_same_v<T, Jet>) {
        // The classic first-plugin mistake: the value of θ only, so ∂P/∂θ = 0.
        if (flaw_ == Flaw::kCastsToDouble) {
          out.At(row, next) = T(0.4 + (next ? 0.1 : -0.1) * theta[0].a);
          continue;
        }
      }
      out.At(row, next) = 0.4 + (next ? 0.1 : -0.1) * theta[0];
    }
  if (flaw_ == Flaw::kNegative) out.At(3, 1) = T(-0.25);
  if (flaw_ == Flaw::kRowSum) out.At(3, 0) = T(0.9);
  if (flaw_ == Flaw::kNaN) out.At(3, 1) = T(std::numeric_limits<double>::quiet_NaN());
  if (flaw_ == Flaw::kOverflow) out.Entry(8) = T(0.0);  // one entry too many
}
RDFL_DEFINE_MODEL_CLASS_SCALARS(TinyModel)

class TinyDomain final : public Domain {
 public:
  explicit TinyDomain(Flaw flaw) : flaw_(flaw), model_(flaw) {
    problem_.num_states = 2;
    problem_.num_actions = 2;
    problem_.gamma = 0.9;
    problem_.tau = 0.5;
    problem_.basis_names = {"r1", "r0"};
    problem_.rewards = Eigen::MatrixXd::Identity(4, 2);
    if (flaw == Flaw::kThreeBases || flaw == Flaw::kThreeBasesPartial) {
      problem_.basis_names = {"r1", "r0", "r2"};
      problem_.rewards = Eigen::MatrixXd::Identity(4, 3);
    }
    problem_.start = Eigen::Vector2d(0.5, 0.5);
    // The tiny model's rows keep 0.8 (and P*'s 0.8 or 0.9): the rest terminates, declared.
    // bad-deficit declares nothing; bad-never-filled declares termination, so that only
    // the never-filled check is left to catch its forgotten branch.
    problem_.termination = flaw == Flaw::kUndeclaredDeficit ? Termination::None() : Termination::AnyRow();
    if (Stochastic(flaw)) {
      true_ = TransitionsFromTriplets(4, 2,
                                      {{0, 0, 0.5},
                                       {0, 1, 0.5},
                                       {1, 0, 0.3},
                                       {1, 1, 0.7},
                                       {2, 0, 0.4},
                                       {2, 1, 0.6},
                                       {3, 0, 0.2},
                                       {3, 1, 0.8}});
      return;
    }
    true_ = TransitionsFromTriplets(4, 2,
                                    {{0, 0, 0.5},
                                     {0, 1, 0.4},
                                     {1, 0, 0.3},
                                     {1, 1, 0.6},
                                     {2, 0, 0.4},
                                     {2, 1, 0.4},
                                     {3, 0, 0.2},
                                     {3, 1, 0.7}});
  }
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return true_; }
  DomainDefaults defaults() const override {
    if (flaw_ != Flaw::kThreeBasesPartial) return Domain::defaults();
    DomainDefaults d;  // w_train and pw left at their K = 2 texts
    d.restarts = 1;
    return d;
  }
  Eigen::VectorXd FitMle(std::uint64_t) const override {
    const char* fail = std::getenv("RDFL_FIXTURE_FAIL_RANK");
    const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
    if (flaw_ == Flaw::kFailsOnRank && fail != nullptr && rank != nullptr && std::string(fail) == rank)
      throw NumericalError(Cat("fixture: the MLE fit fails on MPI rank ", rank));
    if (flaw_ == Flaw::kFitThrows) throw std::runtime_error("fixture: cannot open the MLE data file");
    if (flaw_ == Flaw::kFitThrowsNumerical) throw NumericalError("fixture: the MLE fit diverged");
    return Eigen::VectorXd::Constant(1, 0.0);
  }
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override {
    if (flaw_ == Flaw::kSimulateThrows) throw std::logic_error("fixture: the simulator is not initialised");
    return Domain::SimulatedReturn(Q, w, kind, tau, planned_on_truth);
  }

 private:
  Flaw flaw_;
  TinyModel model_;
  Problem problem_;
  TransitionsD true_;
};

[[maybe_unused]] void Register(PluginRegistrar& registrar) {
  const auto add = [&](const char* name, Flaw flaw) {
    registrar.AddDomain(name, "test fixture",
                        [flaw](const DomainConfig&) { return std::make_unique<TinyDomain>(flaw); });
  };
#if defined(RDFL_FIXTURE_throws)
  add("tiny-before-throw", Flaw::kNone);  // must not stay registered
  throw std::runtime_error("fixture: cannot read its data file");
#elif defined(RDFL_FIXTURE_throwing)
  registrar.AddDomain("factory-throws", "test fixture", [](const DomainConfig&) -> std::unique_ptr<Domain> {
    throw std::runtime_error("fixture: cannot read its data file");
  });
  registrar.AddDomain("factory-throws-numerical", "test fixture",
                      [](const DomainConfig&) -> std::unique_ptr<Domain> {
                        throw NumericalError("fixture: the true dynamics did not converge");
                      });
  registrar.AddDomain("factory-throws-int", "test fixture",
                      [](const DomainConfig&) -> std::unique_ptr<Domain> { throw 42; });
  add("fit-throws", Flaw::kFitThrows);
  add("fit-throws-numerical", Flaw::kFitThrowsNumerical);
  add("simulate-throws", Flaw::kSimulateThrows);
#elif defined(RDFL_FIXTURE_duplicate)
  add("tiny-unique", Flaw::kNone);
  add("toy", Flaw::kNone);
#else
  add("tiny-good", Flaw::kNone);
  add("bad-negative", Flaw::kNegative);
  add("bad-row-sum", Flaw::kRowSum);
  add("bad-nan", Flaw::kNaN);
  add("bad-unwritten", Flaw::kUnwritten);
  add("bad-overflow", Flaw::kOverflow);
  add("bad-sizes", Flaw::kSizes);
  add("bad-outside-pattern", Flaw::kOutsidePattern);
  add("tiny-fails-on-rank", Flaw::kFailsOnRank);
  add("zero-gradient", Flaw::kCastsToDouble);
  add("bad-deficit", Flaw::kUndeclaredDeficit);
  add("bad-never-filled", Flaw::kNeverFilled);
  add("tiny-three-bases", Flaw::kThreeBases);
  add("tiny-three-bases-partial", Flaw::kThreeBasesPartial);
#endif
}

}  // namespace

#if defined(RDFL_FIXTURE_bad_version)
extern "C" __attribute__((visibility("default"))) const RdflPluginInfo* rdfl_plugin_info() {
  static const RdflPluginInfo info{RDFL_PLUGIN_API_VERSION + 41, "bad-version", &Register};
  return &info;
}
#elif defined(RDFL_FIXTURE_no_entry)
extern "C" __attribute__((visibility("default"))) int rdfl_something_else() { return 0; }
#else
RDFL_PLUGIN("fixture", Register)
#endif
