// Test plugins, one shared library per RDFL_FIXTURE value (test/CMakeLists.txt), each
// exercising one way a plugin can be wrong (test/plugin_loader_test.cc):
//   bad_version  the entry point reports another plugin API version
//   no_entry     no rdfl_plugin_info symbol at all
//   duplicate    registers "toy", a built-in name
//   throws       its registration function throws
//   bad_models   registers tiny domains whose models break one rule each, and
//                "tiny-fails-on-rank" whose MLE fit throws a NumericalError on the MPI
//                rank named by RDFL_FIXTURE_FAIL_RANK (test/mpi_sweep_test.cc)
#include <cmath>
#include <cstdlib>
#include <limits>
#include <memory>
#include <stdexcept>

#include "core/domain.h"
#include "core/error.h"
#include "core/plugin_api.h"

namespace {

using namespace rdfl;

// How the "bad-*" model breaks its last row (s=1, a=1).
enum class Flaw { kNone, kNegative, kRowSum, kNaN, kUnwritten, kOverflow, kSizes, kFailsOnRank };

// Two states, two actions, every row dense; P_θ(s' | s, a) = 0.4 ± θ·0.1.
class TinyModel final : public ModelClass {
  RDFL_MODEL_CLASS_SCALARS()
 public:
  explicit TinyModel(Flaw flaw) : flaw_(flaw) {
    pattern_ = std::make_shared<SparsityPattern>(SparsityPattern::FromRows(2, {{0, 1}, {0, 1}, {0, 1}, {0, 1}}));
  }
  int num_params() const override { return 1; }
  Eigen::VectorXd lower_bounds() const override { return Eigen::VectorXd::Constant(1, -1.0); }
  Eigen::VectorXd upper_bounds() const override { return Eigen::VectorXd::Constant(1, 1.0); }
  Eigen::VectorXd default_theta() const override { return Eigen::VectorXd::Constant(flaw_ == Flaw::kSizes ? 2 : 1, 0.2); }
  std::shared_ptr<const SparsityPattern> pattern() const override { return pattern_; }

 private:
  Flaw flaw_;
  std::shared_ptr<const SparsityPattern> pattern_;
};

template <class T>
void TinyModel::TransitionsT(const T* theta, T* values) const {
  const int written = flaw_ == Flaw::kUnwritten ? 7 : 8;
  for (int e = 0; e < written; ++e) values[e] = 0.4 + (e % 2 ? 0.1 : -0.1) * theta[0];
  if (flaw_ == Flaw::kNegative) values[7] = T(-0.25);
  if (flaw_ == Flaw::kRowSum) values[6] = T(0.9);
  if (flaw_ == Flaw::kNaN) values[7] = T(std::numeric_limits<double>::quiet_NaN());
  if (flaw_ == Flaw::kOverflow) values[8] = T(0.0);  // one entry too many (the validator's guard)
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
    problem_.start = Eigen::Vector2d(0.5, 0.5);
    true_ = TransitionsFromTriplets(4, 2, {{0, 0, 0.5}, {0, 1, 0.4}, {1, 0, 0.3}, {1, 1, 0.6},
                                           {2, 0, 0.4}, {2, 1, 0.4}, {3, 0, 0.2}, {3, 1, 0.7}});
  }
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override { return true_; }
  Eigen::VectorXd FitMle(std::uint64_t) const override {
    const char* fail = std::getenv("RDFL_FIXTURE_FAIL_RANK");
    const char* rank = std::getenv("OMPI_COMM_WORLD_RANK");
    if (flaw_ == Flaw::kFailsOnRank && fail != nullptr && rank != nullptr && std::string(fail) == rank)
      throw NumericalError(Cat("fixture: the MLE fit fails on MPI rank ", rank));
    return Eigen::VectorXd::Constant(1, 0.0);
  }

 private:
  Flaw flaw_;
  TinyModel model_;
  Problem problem_;
  TransitionsD true_;
};

[[maybe_unused]] void Register(PluginRegistrar& registrar) {
  const auto add = [&](const char* name, Flaw flaw) {
    registrar.AddDomain(name, "test fixture", [flaw](const DomainConfig&) { return std::make_unique<TinyDomain>(flaw); });
  };
#if defined(RDFL_FIXTURE_throws)
  add("tiny-before-throw", Flaw::kNone);  // must not stay registered
  throw std::runtime_error("fixture: cannot read its data file");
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
  add("tiny-fails-on-rank", Flaw::kFailsOnRank);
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
