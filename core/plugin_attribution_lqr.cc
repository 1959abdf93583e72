// The LQR counterpart of plugin_attribution.cc's wrappers: every call into a plugin's LQR
// domain — its model class, its MLE, its simulator's steps — rethrows what the plugin
// throws as "domain 'NAME': … [plugin PATH]".
#include <utility>

#include "core/plugin_attribution.h"

namespace rdfl {

namespace {

class AttributedLqrModel final : public LinearGaussianModelClass {
 public:
  AttributedLqrModel(const LinearGaussianModelClass& inner, const std::string& name, const std::string& path)
      : inner_(inner), name_(name), path_(path) {}
  int num_params() const override {
    return Attributed(name_, path_, [&] { return inner_.num_params(); });
  }
  int state_dim() const override {
    return Attributed(name_, path_, [&] { return inner_.state_dim(); });
  }
  int control_dim() const override {
    return Attributed(name_, path_, [&] { return inner_.control_dim(); });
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
  void Evaluate(const double* theta, LinearGaussian<double>* out) const override {
    Attributed(name_, path_, [&] { inner_.Evaluate(theta, out); });
  }
  void Evaluate(const Jet* theta, LinearGaussian<Jet>* out) const override {
    Attributed(name_, path_, [&] { inner_.Evaluate(theta, out); });
  }
  using LinearGaussianModelClass::Evaluate;

 private:
  const LinearGaussianModelClass& inner_;
  const std::string& name_;
  const std::string& path_;
};

class AttributedLqrDomain final : public LqrDomain {
 public:
  AttributedLqrDomain(std::unique_ptr<LqrDomain> inner, std::string name, std::string path)
      : inner_(std::move(inner)),
        name_(std::move(name)),
        path_(std::move(path)),
        model_(Attributed(name_, path_, [&]() -> const LinearGaussianModelClass& { return inner_->model(); }),
               name_, path_),
        setting_(Attributed(name_, path_, [&] { return inner_->setting(); })) {
    if (setting_.truth.simulator) {  // the simulator's steps are plugin code too
      Simulator& s = *setting_.truth.simulator;
      auto step = s.step;
      auto step_jet = s.step_jet;
      const std::string* name_ref = &name_;
      const std::string* path_ref = &path_;
      if (step)
        s.step = [step, name_ref, path_ref](const Eigen::VectorXd& x, const Eigen::VectorXd& u,
                                            const Eigen::VectorXd& e) {
          return Attributed(*name_ref, *path_ref, [&] { return step(x, u, e); });
        };
      if (step_jet)
        s.step_jet = [step_jet, name_ref, path_ref](const VectorX<Jet>& x, const VectorX<Jet>& u,
                                                    const Eigen::VectorXd& e) {
          return Attributed(*name_ref, *path_ref, [&] { return step_jet(x, u, e); });
        };
    }
  }
  const LinearGaussianModelClass& model() const override { return model_; }
  const LqrSetting& setting() const override { return setting_; }
  DomainDefaults defaults() const override {
    return Attributed(name_, path_,
                      [&] { return DefaultsValidFor(inner_->defaults(), inner_->num_bases()); });
  }
  Eigen::VectorXd FitMle(std::uint64_t seed) const override {
    return Attributed(name_, path_, [&] { return inner_->FitMle(seed); });
  }

 private:
  std::unique_ptr<LqrDomain> inner_;
  std::string name_, path_;
  AttributedLqrModel model_;
  LqrSetting setting_;  // a copy, its simulator's steps attributed
};

}  // namespace

LqrDomainFactory AttributedLqrFactory(LqrDomainFactory factory, std::string name, std::string path) {
  return [factory = std::move(factory), name = std::move(name),
          path = std::move(path)](const DomainConfig& config) -> std::unique_ptr<LqrDomain> {
    std::unique_ptr<LqrDomain> domain;
    try {
      domain = factory(config);
    } catch (...) {
      RethrowAttributed(name, path);
    }
    if (!domain) return domain;  // the registry reports "returned nothing"
    return std::make_unique<AttributedLqrDomain>(std::move(domain), name, path);
  };
}

}  // namespace rdfl
