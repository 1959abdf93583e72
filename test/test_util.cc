#include "test/test_util.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

namespace rdfl::test {

namespace {
std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  std::remove(path.c_str());
  return s.str();
}
}  // namespace

CommandResult RunCommand(const std::string& command) {
  static int counter = 0;
  const std::string base = Cat("/tmp/rdfl_test_", ::getpid(), "_", counter++);
  const int raw = std::system((command + " >" + base + ".out 2>" + base + ".err").c_str());
  CommandResult r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = Slurp(base + ".out");
  r.err = Slurp(base + ".err");
  return r;
}

CommandResult RunRdfl(const std::string& args) { return RunCommand(std::string(RDFL_BINARY) + " " + args); }

}  // namespace rdfl::test
