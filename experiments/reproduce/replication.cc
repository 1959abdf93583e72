#include "experiments/reproduce/replication.h"

namespace rdfl {

std::string ReplicationText(Replication r) {
  switch (r) {
    case Replication::kOptimiserAndSampling:
      return "optimiser seeds and MLE samples (true dynamics fixed)";
    case Replication::kPatients:
      return "patients (one drawn per seed)";
    case Replication::kProblemInstances:
      return "problem instances (true dynamics drawn per seed)";
  }
  return "?";
}

}  // namespace rdfl
