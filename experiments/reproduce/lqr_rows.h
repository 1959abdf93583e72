#pragma once
// The LQR rows of Table 1 (`rdfl reproduce table1`): the paper's cancer setting planned by
// soft LQR (cancer-lqr, docs/domains/cancer-lqr.md) beside the grid rows and the paper's.
// True is left out: cancer-lqr's truth is a nonlinear simulator, with no linear model to
// plan with (docs/cli.md, "LQR domains on each command").
#include <string>
#include <vector>

#include "experiments/method/training.h"
#include "experiments/reproduce/replication.h"

namespace rdfl {

struct LqrTableSetting {
  std::string domain;   // a registered LQR domain
  std::string w_train;  // as Table 1's grid settings
  std::string pw;
  std::vector<Method> methods;
  Replication replication = Replication::kPatients;  // cancer-lqr draws the patient per seed
};

// The settings, in the order they are written; each one is a cached sweep like the grid's.
std::vector<LqrTableSetting> LqrTable1Settings();

}  // namespace rdfl
