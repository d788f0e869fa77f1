#pragma once
/// SIGINT, SIGTERM and SIGHUP stop a swath program cleanly: within a second, its temporary
/// files removed, nothing new under a final name, one line on stderr saying what was
/// interrupted, and exit status 128 + the signal (130, 143, 129), as a shell reports a
/// process killed by it. A cluster's scheduler ends jobs with SIGTERM at their time limit.
///
/// How. handleInterruptions() blocks the three signals in the calling thread, and so in every
/// thread started afterwards, and starts one thread that waits for them (sigwait: no code runs
/// in a signal handler). On the first signal, interruptionSignal() becomes that signal: every
/// Progress then asks its work to stop (the pipelines' own cancellation path, which removes
/// their temporary files) and moveIntoPlace publishes nothing more. The program calls
/// exitInterrupted() once its work has unwound; should the work not unwind within the grace
/// period (a long GDAL call that takes no progress callback), or a second signal come, the
/// waiting thread removes the pending temporary files itself and ends the process.

#include <string>

namespace swath {

/// Installs the handling described above for the program's `command` (named in the line).
/// Call it first in main, before any other thread exists. `graceS`: how long the work may take
/// to unwind after the signal.
void handleInterruptions(std::string command, double graceS = 0.5);

/// 0, or the first of SIGINT, SIGTERM, SIGHUP received since handleInterruptions().
int interruptionSignal() noexcept;

/// "SIGINT", "SIGTERM", "SIGHUP" (or "signal N").
std::string signalName(int signal);

/// Removes the pending temporary files, prints the line and ends the process with 128 +
/// interruptionSignal(). Call only once interruptionSignal() is non-zero.
[[noreturn]] void exitInterrupted();

}  // namespace swath
