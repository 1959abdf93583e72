#pragma once
// The kind of replication a reproduce setting's seeds give: what its tables' and map's
// standard errors measure.
#include <string>

namespace rdfl {

// What a setting's seeds vary, hence what the s.e. of its paired differences measures
// (docs/reproducing.md, "Replication"). Every seed also varies the optimiser's starting
// points and (where the MLE samples) the MLE's transitions; the kinds differ in whether the
// true dynamics vary too. The default is the weakest claim; reproduce's tests check each
// setting's claim against its domain (two seeds, same true MDP or not).
enum class Replication {
  kOptimiserAndSampling,  // the true dynamics are fixed (toy, mountain car, point mass)
  kPatients,              // cancer: the true dynamics' patient is drawn per seed
  kProblemInstances,      // the benchmark domains: the true dynamics are drawn per seed
};
// "problem instances (true dynamics drawn per seed)", …: the results' "replication" field.
std::string ReplicationText(Replication r);

}  // namespace rdfl
