#pragma once
// The state nearly every domain holds, and the accessors that read it: its Problem (the
// model's discretisation), its model class, the true transitions on that discretisation
// and its suggested defaults. A domain derives from BasicDomain<ItsModel>, fills the
// protected members in its constructor, and overrides only what differs (FitMle, and
// true_problem / q_lift / SimulatedReturn where it has them).
//
// The model is held by unique_ptr (built in the constructor body, after the members it
// reads, e.g. a grid); Domain being non-movable keeps such references valid.
#include <memory>

#include "core/domain.h"

namespace rdfl {

template <class Model>
class BasicDomain : public Domain {
 public:
  const Problem& problem() const override { return problem_; }
  const ModelClass& model() const override { return *model_; }
  const TransitionsD& true_transitions() const override { return true_; }
  DomainDefaults defaults() const override { return DefaultsValidFor(defaults_, problem_.num_bases()); }

 protected:
  explicit BasicDomain(DomainDefaults defaults = {}) : defaults_(std::move(defaults)) {}
  const Model& typed_model() const { return *model_; }

  Problem problem_;
  std::unique_ptr<Model> model_;
  TransitionsD true_;
  DomainDefaults defaults_;
};

}  // namespace rdfl
