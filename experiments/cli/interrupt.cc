#include "experiments/cli/interrupt.h"

#include <signal.h>
#include <unistd.h>

#include "core/error.h"

namespace rdfl::cli {

namespace {

constexpr int kSignals[2] = {SIGINT, SIGTERM};
int Slot(int signal_number) { return signal_number == SIGTERM ? 1 : 0; }

void Install(void (*handler)(int)) {
  struct sigaction action {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  for (int sig : kSignals) ::sigaction(sig, &action, nullptr);
}

void WriteAll(const char* text, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(2, text, size);
    if (n <= 0) return;
    text += n;
    size -= static_cast<std::size_t>(n);
  }
}

// --- exit at once (sweep) ---

struct ExitMessage {
  std::string head[2], tail;
  const std::atomic<int>* done = nullptr;
};
ExitMessage g_exit;

void AppendNumber(char* buffer, std::size_t* at, int value) {
  char digits[12];
  int n = 0;
  do digits[n++] = static_cast<char>('0' + value % 10);
  while ((value /= 10) > 0 && n < 11);
  while (n > 0) buffer[(*at)++] = digits[--n];
}

extern "C" void OnInterruptExit(int signal_number) {
  char buffer[4096];
  std::size_t at = 0;
  const std::string& head = g_exit.head[Slot(signal_number)];
  const std::string& tail = g_exit.tail;
  if (head.size() + tail.size() + 16 < sizeof buffer) {
    for (char c : head) buffer[at++] = c;
    AppendNumber(buffer, &at, g_exit.done ? g_exit.done->load() : 0);
    for (char c : tail) buffer[at++] = c;
    WriteAll(buffer, at);
  }
  ::_exit(128 + signal_number);
}

// --- cooperative stop (train, compare) ---

std::atomic<int> g_signals{0};       // signals received
std::atomic<int> g_first_signal{0};  // the first one's number
std::string g_stop_message[2][2];    // [signal slot][first, second]
static_assert(std::atomic<int>::is_always_lock_free, "the handler needs a lock-free counter");

extern "C" void OnStopSignal(int signal_number) {
  int none = 0;  // recorded before it is counted: a poll that sees the count sees the signal
  g_first_signal.compare_exchange_strong(none, signal_number);
  const int received = g_signals.fetch_add(1) + 1;
  const std::string& message = g_stop_message[Slot(signal_number)][received == 1 ? 0 : 1];
  WriteAll(message.data(), message.size());
  if (received >= 2) {  // a third signal takes the default action: the process ends at once
    struct sigaction action {};
    action.sa_handler = SIG_DFL;
    sigemptyset(&action.sa_mask);
    for (int sig : kSignals) ::sigaction(sig, &action, nullptr);
  }
}

}  // namespace

void ExitOnInterrupt(const std::string& head_int, const std::string& head_term, const std::string& tail,
                     const std::atomic<int>* done) {
  g_exit.head[0] = head_int;
  g_exit.head[1] = head_term;
  g_exit.tail = tail;
  g_exit.done = done;
  Install(OnInterruptExit);
}

StopToken InstallCooperativeStop(const std::string& command) {
  const std::string lead = ::isatty(2) ? "\n" : "";
  for (int k = 0; k < 2; ++k) {
    const std::string name = k == 0 ? "SIGINT" : "SIGTERM";
    g_stop_message[k][0] = Cat(lead, command, ": ", name,
                               ": stopping after the current step; the best theta so far is scored and kept "
                               "(a second signal skips the scoring)\n");
    g_stop_message[k][1] = Cat(lead, command, ": ", name,
                               " again: stopping without scoring (a third signal ends rdfl at once, "
                               "keeping nothing)\n");
  }
  g_signals.store(0);
  g_first_signal.store(0);
  Install(OnStopSignal);
  return StopToken([] {
    const int n = g_signals.load();
    return n >= 2 ? StopToken::kStopUnscored : n == 1 ? StopToken::kStop : StopToken::kRun;
  });
}

int InterruptSignal() { return g_first_signal.load(); }

std::string InterruptSignalName() {
  const int sig = InterruptSignal();
  return sig == SIGINT ? "SIGINT" : sig == SIGTERM ? "SIGTERM" : sig == 0 ? "" : Cat("signal ", sig);
}

int InterruptExitCode() { return InterruptSignal() == 0 ? 0 : 128 + InterruptSignal(); }

}  // namespace rdfl::cli
