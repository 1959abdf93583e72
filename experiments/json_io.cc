#include "experiments/json_io.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "core/error.h"
#include "experiments/file_output.h"

namespace rdfl {

nlohmann::json ToJson(const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); }

nlohmann::json PreferenceJson(const Preference& w) {
  if (w.size() == 2) return w[0];
  return ToJson(w);
}

nlohmann::json ToJson(const GradientHealth& h) {
  return {{"max_planner_iterations", h.max_planner_iterations},
          {"max_planner_residual", h.max_planner_residual},
          {"min_rcond", h.min_rcond},
          {"max_adjoint_residual", h.max_adjoint_residual},
          {"jet_passes", h.jet_passes}};
}

nlohmann::json ToJson(const DeployedEvaluation& e) {
  nlohmann::json per_w = nlohmann::json::array();
  for (const auto& r : e.per_w) per_w.push_back({{"w", PreferenceJson(r.w)}, {"J", r.J}});
  return {{"per_w", per_w}, {"J_avg", e.J_avg}};
}

nlohmann::json ToJson(const GradientCheckReport& r) {
  return {{"ok", r.ok},
          {"theta", ToJson(r.theta)},
          {"value", r.value},
          {"max_rel_error", r.rel_error_fd},
          {"max_rel_error_unrolled", r.rel_error_unrolled},
          {"identity_residual", r.identity_residual},
          {"directional", r.directional},
          {"gradient_ift", ToJson(r.ift)},
          {"gradient_unrolled", ToJson(r.unrolled)},
          {"gradient_fd", ToJson(r.fd)},
          {"taylor", {{"passed", r.taylor.passed},
                      {"verdict", r.taylor.verdict},
                      {"steps", r.taylor.steps},
                      {"remainders", r.taylor.remainders}}},
          {"health", ToJson(r.health)},
          {"failures", r.log}};
}

void WriteFileAtomic(const std::string& path, const std::string& contents) {
  // A unique temporary in the same folder (rename is atomic only within a file system),
  // written and fsync'ed before the rename, so that readers — and a run killed at any
  // moment — see the old file or the new one, never a mixture or a truncated file.
  CreateParentFolders(path);                  // `--out deep/x.json` in a fresh clone
  const std::size_t slash = path.rfind('/');  // temporaries of `path` left by killed runs
  RemoveStrayTemporaries(slash == std::string::npos ? "." : path.substr(0, std::max<std::size_t>(slash, 1)),
                         {path.substr(slash == std::string::npos ? 0 : slash + 1)},
                         /*only_dead_owners=*/true);
  static std::atomic<unsigned> counter{0};
  const std::string tmp = Cat(path, ".tmp.", ::getpid(), ".", counter++);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(Cat("--out: cannot write '", path, "': ", std::strerror(errno), " (is the folder there and writable?)"));
  std::size_t done = 0;
  while (done < contents.size()) {
    const ssize_t n = ::write(fd, contents.data() + done, contents.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      std::remove(tmp.c_str());
      throw InputError(Cat("--out: writing '", tmp, "' failed: ", why));
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    std::remove(tmp.c_str());
    throw InputError(Cat("--out: flushing '", tmp, "' failed: ", std::strerror(errno)));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(Cat("--out: cannot rename '", tmp, "' to '", path, "': ", why));
  }
}

}  // namespace rdfl
