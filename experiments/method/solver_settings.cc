#include "experiments/method/solver_settings.h"

#include "core/error.h"
#include "core/parse.h"

namespace rdfl {

namespace {

using Kind = SolverSetting::Kind;

int IntText(const std::string& text, const std::string& flag) {
  const long long v = ParseInt(text, "--" + flag);
  // Wider than any accepted range, only so that the cast cannot wrap; Validate() checks.
  if (v < -1000000000LL || v > 1000000000LL)
    throw InputError(Cat("--", flag, ": ", text, " is out of range (see `--help`)"));
  return static_cast<int>(v);
}

std::string OnOff(bool on) { return on ? "on" : "off"; }

bool ParseOnOff(const std::string& text, const std::string& flag) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw InputError(Cat("--", flag, ": expected on or off (got ", Quoted(text), ")"));
}

// An int field of the options: parsed here, range-checked by Validate().
template <class Field>
SolverSetting IntSetting(std::string flag, std::string help, Kind kind, Field field) {
  SolverSetting s{flag, "N", std::move(help), kind, nullptr, nullptr};
  s.set = [flag, field](const std::string& text, ObjectiveOptions* o) { field(*o) = IntText(text, flag); };
  s.get = [field](const ObjectiveOptions& o) { return std::to_string(field(o)); };
  return s;
}

template <class Field>
SolverSetting DoubleSetting(std::string flag, std::string help, Kind kind, Field field) {
  SolverSetting s{flag, "X", std::move(help), kind, nullptr, nullptr};
  s.set = [flag, field](const std::string& text, ObjectiveOptions* o) {
    field(*o) = ParseDouble(text, "--" + flag);
  };
  s.get = [field](const ObjectiveOptions& o) { return RoundTripText(field(o)); };
  return s;
}

std::vector<SolverSetting> MakeSettings() {
  const ObjectiveOptions d;
  std::vector<SolverSetting> s;
  s.push_back(DoubleSetting(
      "tau",
      Cat("soft-Bellman temperature τ in [", ObjectiveOptions::kMinTau, ", ", ObjectiveOptions::kMaxTau,
          "] (default: the domain's)"),
      Kind::kPlanner, [](auto& o) -> auto& { return o.tau; }));
  // A given τ is checked now: stored, 0 would read as "the domain's τ" (the flag left out).
  s.back().set = [](const std::string& text, ObjectiveOptions* o) {
    o->tau = ParseDouble(text, "--tau");
    ObjectiveOptions::ValidateTau(o->tau);
  };
  s.push_back({"planner", "METHOD", "fixed-point solver: newton | value-iteration (default newton)",
               Kind::kPlanner,
               [](const std::string& t, ObjectiveOptions* o) { o->planner.method = ParsePlannerMethod(t); },
               [](const ObjectiveOptions& o) { return ToString(o.planner.method); }});
  s.push_back({"lu", "BACKEND", "sparse LU backend: umfpack | klu | eigen (default umfpack)", Kind::kPlanner,
               [](const std::string& t, ObjectiveOptions* o) { o->planner.lu = ParseLuBackend(t); },
               [](const ObjectiveOptions& o) { return ToString(o.planner.lu); }});
  s.push_back(DoubleSetting(
      "tolerance",
      Cat("relative sup-norm tolerance of fixed points, in [", PlannerOptions::kMinTolerance, ", ",
          PlannerOptions::kMaxTolerance, "] (default ", d.planner.tolerance, ")"),
      Kind::kPlanner, [](auto& o) -> auto& { return o.planner.tolerance; }));
  s.push_back(IntSetting(
      "threads", "threads over the preference grid, in [1, 1024] (default 1)", Kind::kParallel,
      [](auto& o) -> auto& { return o.threads; }));
  s.push_back(
      {"reuse", "on|off",
       "share work between preferences (chains, GMRES on nearby factorisations; docs/performance.md); "
       "off: every Newton step and evaluation factorises, the reference path (default on)",
       Kind::kReuse,
       [](const std::string& t, ObjectiveOptions* o) { o->reuse.enabled = ParseOnOff(t, "reuse"); },
       [](const ObjectiveOptions& o) { return OnOff(o.reuse.enabled); }});
  s.push_back(
      {"preconditioner", "KIND",
       "GMRES preconditioner of the reuse path: ilu0 (each system's own ILU(0), O(n); γ < 1 only) | "
       "nearby-lu (a neighbouring system's sparse LU) (default ilu0)",
       Kind::kReuse,
       [](const std::string& t, ObjectiveOptions* o) { o->reuse.preconditioning = ParsePreconditioning(t); },
       [](const ObjectiveOptions& o) { return ToString(o.reuse.preconditioning); }});
  s.push_back(IntSetting(
      "chains",
      Cat("independent preference chains of the reuse path, in [1, ", ReuseOptions::kMaxChains, "] (default ",
          d.reuse.chains, ")"),
      Kind::kReuse, [](auto& o) -> auto& { return o.reuse.chains; }));
  s.push_back(DoubleSetting(
      "krylov-tolerance",
      Cat("GMRES tolerance of the reuse path's V^π, ρ and adjoint solves, in [",
          ReuseOptions::kMinKrylovTolerance, ", ", ReuseOptions::kMaxKrylovTolerance, "] (default ",
          d.reuse.krylov.tolerance, ")"),
      Kind::kReuse, [](auto& o) -> auto& { return o.reuse.krylov.tolerance; }));
  s.push_back(IntSetting(
      "krylov-iterations",
      Cat("GMRES budget (--preconditioner nearby-lu) before refactorising, in [0, ",
          ReuseOptions::kMaxIterations, "]; 0: always factorise (default ", d.reuse.krylov.max_iterations,
          ")"),
      Kind::kReuse, [](auto& o) -> auto& { return o.reuse.krylov.max_iterations; }));
  s.push_back(IntSetting(
      "ilu-iterations",
      Cat("GMRES budget with --preconditioner ilu0 before factorising, in [1, ", ReuseOptions::kMaxIterations,
          "] (default ", d.reuse.ilu_krylov.max_iterations, ")"),
      Kind::kReuse, [](auto& o) -> auto& { return o.reuse.ilu_krylov.max_iterations; }));
  s.push_back(IntSetting(
      "refresh-after",
      Cat("GMRES iterations after which a solved system becomes the new reference LU, in [0, ",
          ReuseOptions::kMaxIterations, "] (default ", d.reuse.refresh_after, ")"),
      Kind::kReuse, [](auto& o) -> auto& { return o.reuse.refresh_after; }));
  return s;
}

}  // namespace

const std::vector<SolverSetting>& SolverSettings() {
  static const std::vector<SolverSetting> settings = MakeSettings();
  return settings;
}

void SetSolverSetting(const std::string& flag, const std::string& text, ObjectiveOptions* options) {
  for (const auto& s : SolverSettings())
    if (s.flag == flag) return s.set(text, options);
  std::string known;
  for (const auto& s : SolverSettings()) known += (known.empty() ? "" : ", ") + s.flag;
  throw InputError(Cat("solver settings: unknown setting '", flag, "' (known: ", known, ")"));
}

std::vector<std::pair<std::string, std::string>> NonDefaultSolverSettings(const ObjectiveOptions& options,
                                                                          SolverSetting::Kind kind) {
  const ObjectiveOptions defaults;
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& s : SolverSettings())
    if (s.kind == kind && s.get(options) != s.get(defaults)) out.emplace_back(s.flag, s.get(options));
  return out;
}

}  // namespace rdfl
