#include "experiments/cli/help.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/error.h"
#include "experiments/method/solver_settings.h"

namespace rdfl::cli {

namespace po = boost::program_options;

std::string ValueName(const std::string& flag) {
  // The solver settings name their own values (SolverSettings()); these are the other flags.
  static const std::map<std::string, std::string> names = {
      {"anneal-stages", "N"},
      {"anneal-tau", "T"},
      {"cache", "DIR"},
      {"config", "FILE"},
      {"delta", "X"},
      {"dir", "DIR"},
      {"docs", "DIR"},
      {"domain", "NAME"},
      {"domain-option", "KEY=VALUE"},
      {"dual-steps", "N"},
      {"eval-pw", "SPEC"},
      {"figure-seeds", "N"},
      {"grad-mode", "MODE"},
      {"iterations", "N"},
      {"jobs", "N"},
      {"lambda", "X[,X...]"},
      {"learning-rate", "X"},
      {"method", "METHOD"},
      {"methods", "M[,M...]"},
      {"objective", "OBJ"},
      {"out", "PATH"},
      {"policy", "KIND"},
      {"pw-reestimate-every", "N"},
      {"pw-schedule", "SCHEDULE"},
      {"pw-tolerance", "EPS"},
      {"pw-reference", "PIECES"},
      {"reference-points", "N"},
      {"rules", "RULE[,RULE...]"},
      {"points", "N[,N...]"},
      {"tolerances", "EPS[,EPS...]"},
      {"pw", "SPEC"},
      {"pw-points", "N"},
      {"pw-rule", "RULE"},
      {"repeat", "N"},
      {"restarts", "N"},
      {"seed", "N"},
      {"seeds", "N"},
      {"shard", "I/N"},
      {"size", "N"},
      {"theta", "V1,V2,..."},
      {"epsilon", "E"},
      {"w", "W1,W2,..."},
      {"w-train", "W"},
      {"what", "TARGET"},
      {"only", "ID,..."},
      {"rtol", "X"},
      {"atol", "X"},
      {"axis", "NAME=VALUES"},
      {"folders", "DIR"},
      {"fd-step", "auto|H"},
  };
  for (const SolverSetting& s : SolverSettings())
    if (s.flag == flag) return s.value_name;
  const auto it = names.find(flag);
  return it == names.end() ? "VALUE" : it->second;
}

namespace {

// Words of `text` on lines of at most `width` columns, each line after the first indented.
std::string Wrap(const std::string& text, std::size_t indent, std::size_t width) {
  std::istringstream words(text);
  std::string word, line, out;
  std::size_t column = indent;
  while (words >> word) {
    if (!line.empty() && column + 1 + word.size() > width) {
      out += line + "\n" + std::string(indent, ' ');
      line.clear();
      column = indent;
    }
    if (!line.empty()) {
      line += ' ';
      ++column;
    }
    line += word;
    column += word.size();
  }
  return out + line;
}

}  // namespace

void PrintHelp(std::ostream& out, const std::string& usage, const po::options_description& desc,
               const po::options_description* more) {
  constexpr std::size_t kWidth = 110, kColumn = 34;
  out << usage << "\n";
  // Boost 1.74 has no caption() accessor: its own rendering starts with "caption:".
  std::ostringstream boost_text;
  boost_text << desc;
  const std::string first = boost_text.str().substr(0, boost_text.str().find('\n'));
  if (!first.empty() && first[0] != ' ')
    out << "\n" << Wrap(first.substr(0, first.find_last_not_of(':') + 1), 0, kWidth) << "\n";
  out << "\noptions:\n";
  auto options = desc.options();
  if (more) options.insert(options.end(), more->options().begin(), more->options().end());
  for (const auto& option : options) {
    const std::string name = option->long_name();
    std::string left = "  --" + name;
    const auto& semantic = option->semantic();
    if (semantic->max_tokens() > 0) {
      left += " " + ValueName(name);
      // Boost's "arg (=value)" carries the default; keep it, without the "arg".
      const std::string format = option->format_parameter();
      const std::size_t open = format.find("(=");
      if (open != std::string::npos) left += " " + format.substr(open);
    }
    const std::string help = option->description();
    if (left.size() + 2 <= kColumn) {
      out << left << std::string(kColumn - left.size(), ' ') << Wrap(help, kColumn, kWidth) << "\n";
    } else {
      out << left << "\n" << std::string(kColumn, ' ') << Wrap(help, kColumn, kWidth) << "\n";
    }
  }
}

namespace {

std::string DefaultsLines(const DomainDefaults& d) {
  std::ostringstream out;
  out.precision(6);
  // The DomainDefaults fields under their flag names (config-file lines), then facts.
  for (const auto& [flag, text] : DefaultsFields(d))
    out << "  " << flag << std::string(flag.size() < 14 ? 14 - flag.size() : 1, ' ') << "= " << text << "\n";
  return out.str();
}

template <class Model>
std::string ParameterLine(const Model& m) {
  std::ostringstream out;
  out.precision(6);
  out << "  parameters    = " << m.num_params();
  const auto names = m.param_names();
  const Eigen::VectorXd lo = m.lower_bounds(), hi = m.upper_bounds(), th = m.default_theta();
  const int shown = std::min<int>(m.num_params(), 6);
  for (int j = 0; j < shown; ++j)
    out << (j ? "; " : " (") << names[j] << " = " << th[j] << " in [" << lo[j] << ", " << hi[j] << "]";
  if (shown > 0) out << (m.num_params() > shown ? "; ...)" : ")");
  out << "\n";
  return out.str();
}

}  // namespace

std::string DescribeDefaults(const Domain& domain) {
  const DomainDefaults d = domain.defaults();
  const Problem& p = domain.problem();
  std::ostringstream out;
  out << DefaultsLines(d) << "  tau           = " << p.tau << "\n"
      << "  gamma         = " << p.gamma << "\n"
      << "  states        = " << p.num_states << ", actions " << p.num_actions
      << ", reward bases K = " << p.num_bases() << "\n";
  return out.str() + ParameterLine(domain.model());
}

std::string DescribeDefaults(const LqrDomain& domain) {
  const LqrSetting& s = domain.setting();
  std::ostringstream out;
  out << DefaultsLines(domain.defaults()) << "  tau           = " << s.tau << "\n"
      << "  gamma         = " << s.gamma << "\n"
      << "  horizon       = " << s.horizon << "\n"
      << "  states        = " << domain.model().state_dim() << " (continuous), controls "
      << domain.model().control_dim() << ", reward bases K = " << s.bases.size() << "\n"
      << "  truth         = "
      << (s.truth.linear ? "linear-Gaussian (exact returns)" : "simulator (Monte Carlo)") << "\n";
  return out.str() + ParameterLine(domain.model());
}

void RefuseRenamedFlags(const std::string& command, const std::vector<std::string>& args) {
  struct Renamed {
    const char* command;  // nullptr: every command
    const char* old_flag;
    const char* message;
  };
  static const Renamed renamed[] = {
      {"compare", "--lambdas", "renamed to --lambda, which takes a list (--lambda 0,1,10)"},
  };
  for (const auto& arg : args)
    for (const auto& r : renamed) {
      if (r.command && command != r.command) continue;
      const std::string old = r.old_flag;
      if (arg == old || arg.rfind(old + "=", 0) == 0) throw InputError(Cat(old, ": ", r.message));
    }
}

}  // namespace rdfl::cli
