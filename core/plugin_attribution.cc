#include "core/plugin_attribution.h"

#include <exception>
#include <utility>

#include "core/error.h"
#include "core/model_validation.h"

namespace rdfl {

std::string AttributeToPlugin(const std::string& message, const std::string& domain,
                              const std::string& path) {
  const std::string prefix = Cat("domain '", domain, "'"), suffix = Cat(" [plugin ", path, "]");
  std::string out = message.rfind(prefix, 0) == 0 ? message : Cat(prefix, ": ", message);
  const bool has_suffix =
      out.size() >= suffix.size() && out.compare(out.size() - suffix.size(), suffix.size(), suffix) == 0;
  return has_suffix ? out : out + suffix;
}

void RethrowAttributed(const std::string& domain, const std::string& path) {
  try {
    throw;
  } catch (const NumericalError& e) {
    throw NumericalError(AttributeToPlugin(e.what(), domain, path));
  } catch (const InputError& e) {
    throw InputError(AttributeToPlugin(e.what(), domain, path));
  } catch (const std::exception& e) {
    throw InputError(AttributeToPlugin(Cat("the plugin threw: ", e.what()), domain, path));
  } catch (...) {
    throw InputError(AttributeToPlugin("the plugin threw a non-standard exception", domain, path));
  }
}

namespace {

class AttributedModel final : public ModelClass {
 public:
  AttributedModel(const ModelClass& inner, const std::string& name, const std::string& path)
      : inner_(inner), name_(name), path_(path) {}
  int num_params() const override {
    return Attributed(name_, path_, [&] { return inner_.num_params(); });
  }
  std::vector<std::string> param_names() const override {
    return Attributed(name_, path_, [&] { return inner_.param_names(); });
  }
  Eigen::VectorXd lower_bounds() const override {
    return Attributed(name_, path_, [&] { return inner_.lower_bounds(); });
  }
  Eigen::VectorXd upper_bounds() const override {
    return Attributed(name_, path_, [&] { return inner_.upper_bounds(); });
  }
  Eigen::VectorXd default_theta() const override {
    return Attributed(name_, path_, [&] { return inner_.default_theta(); });
  }
  std::shared_ptr<const SparsityPattern> pattern() const override {
    return Attributed(name_, path_, [&] { return inner_.pattern(); });
  }
  const RowDependence* row_dependence() const override {
    return Attributed(name_, path_, [&] { return inner_.row_dependence(); });
  }
  void Transitions(const double* theta, double* values) const override {
    Attributed(name_, path_, [&] { inner_.Transitions(theta, values); });
  }
  void Transitions(const Jet* theta, Jet* values) const override {
    Attributed(name_, path_, [&] { inner_.Transitions(theta, values); });
  }
  bool has_vector_jacobian_product() const override {
    return Attributed(name_, path_, [&] { return inner_.has_vector_jacobian_product(); });
  }
  void VectorJacobianProduct(const double* theta, const double* z, double* grad) const override {
    Attributed(name_, path_, [&] { inner_.VectorJacobianProduct(theta, z, grad); });
  }

 private:
  const ModelClass& inner_;
  const std::string& name_;
  const std::string& path_;
};

class AttributedDomain final : public Domain {
 public:
  AttributedDomain(std::unique_ptr<Domain> inner, std::string name, std::string path)
      : inner_(std::move(inner)),
        name_(std::move(name)),
        path_(std::move(path)),
        model_(Attributed(name_, path_, [&]() -> const ModelClass& { return inner_->model(); }), name_,
               path_) {}

  const Problem& problem() const override {
    return Attributed(name_, path_, [&]() -> const Problem& { return inner_->problem(); });
  }
  const ModelClass& model() const override { return model_; }
  const TransitionsD& true_transitions() const override {
    return Attributed(name_, path_, [&]() -> const TransitionsD& { return inner_->true_transitions(); });
  }
  const Problem& true_problem() const override {
    return Attributed(name_, path_, [&]() -> const Problem& { return inner_->true_problem(); });
  }
  const QLift* q_lift() const override {
    return Attributed(name_, path_, [&] { return inner_->q_lift(); });
  }
  DomainDefaults defaults() const override {
    // Read for the domain's K: a K = 3 plugin that overrides defaults() but leaves w_train
    // or pw at their K = 2 values gets the engine's K = 3 ones for those.
    return Attributed(name_, path_,
                      [&] { return DefaultsValidFor(inner_->defaults(), inner_->problem().num_bases()); });
  }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override {
    return Attributed(name_, path_, [&] { return inner_->FitMle(seed); });
  }
  std::optional<double> SimulatedReturn(const Eigen::VectorXd& Q, const Preference& w, PolicyKind kind,
                                        double tau, bool planned_on_truth) const override {
    return Attributed(name_, path_,
                      [&] { return inner_->SimulatedReturn(Q, w, kind, tau, planned_on_truth); });
  }

 private:
  std::unique_ptr<Domain> inner_;
  std::string name_, path_;
  AttributedModel model_;
};

}  // namespace

std::unique_ptr<Domain> AttributeErrors(std::unique_ptr<Domain> domain, std::string name, std::string path) {
  return std::make_unique<AttributedDomain>(std::move(domain), std::move(name), std::move(path));
}

DomainFactory AttributedValidatingFactory(DomainFactory factory, std::string name, std::string path) {
  return [factory = std::move(factory), name = std::move(name),
          path = std::move(path)](const DomainConfig& config) -> std::unique_ptr<Domain> {
    std::unique_ptr<Domain> domain;
    try {
      domain = factory(config);
      if (!domain) return domain;  // the registry reports "returned nothing"
      // Plugin code is the least tested: its model is checked at several θ before use.
      ValidateDomainModel(*domain, name);
    } catch (...) {
      RethrowAttributed(name, path);
    }
    return AttributeErrors(std::move(domain), name, path);
  };
}

}  // namespace rdfl
