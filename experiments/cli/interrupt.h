#pragma once
// SIGINT / SIGTERM for the commands, in one of two ways:
// - exit at once (sweep): its unit of work is a cell whose row is on disk (appended and
//   fsync'ed) as the cell ends, so the handler only prints how far it got and exits;
// - stop cooperatively (train, compare): the first signal asks the training loop to stop
//   after its current Adam step (a StopToken, core/stop_token.h) and score the best θ so
//   far, the second to skip the scoring too, a third ends the process at once (the
//   default action is restored). The command then writes what it kept and exits with
//   InterruptExitCode().
// Either way the exit status is 128 + the first signal's number (130 / 143), as a shell
// reports a process killed by it. Handlers call only write(2), sigaction(2), _exit(2)
// and lock-free atomics; everything they print is prepared before they are installed.
#include <atomic>
#include <string>

#include "core/stop_token.h"

namespace rdfl::cli {

// The sweep's way: on SIGINT / SIGTERM, prints head_int / head_term, *done, tail (one
// line, tail ends with "\n") to stderr and exits with 128 + the signal.
void ExitOnInterrupt(const std::string& head_int, const std::string& head_term, const std::string& tail,
                     const std::atomic<int>* done);

// The training commands' way. `command` names the command in the handler's messages
// ("rdfl train"). Returns the token the training loops poll.
StopToken InstallCooperativeStop(const std::string& command);

// The first signal received since InstallCooperativeStop (0: none), its name ("SIGINT"),
// and the exit status that reports it (128 + signal; 0 without one).
int InterruptSignal();
std::string InterruptSignalName();
int InterruptExitCode();

}  // namespace rdfl::cli
