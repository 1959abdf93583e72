#include "experiments/reproduce/lqr_rows.h"

namespace rdfl {

std::vector<LqrTableSetting> LqrTable1Settings() {
  const std::vector<Method> learned{Method::kDf, Method::kMle, Method::kRdf};
  return {{"cancer-lqr", "0.25", "uniform:0:0.5", learned}, {"cancer-lqr", "0.75", "uniform:0.5:1", learned}};
}

}  // namespace rdfl
