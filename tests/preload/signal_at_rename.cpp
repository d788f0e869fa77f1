/// A test-only LD_PRELOAD library: it sends the process a signal exactly while an output is
/// being moved into place, so that tests/engine/cli/signal_at_rename.sh can check the rename
/// moment deterministically instead of guessing it with a sleep.
///
/// SWATH_TEST_SIGNAL_AT_RENAME="SIGNAL:NAME:WHEN" (for example "TERM:lut.tif:before"): the
/// first rename(2) whose target's file name is NAME sends SIGNAL (INT, TERM or HUP) to the
/// process, then waits until swath's signal thread has taken it (it is no longer pending), and
/// only then renames ("before") or renames first and signals afterwards ("after"). Either way
/// the signal is handled while swath is inside its rename. Other renames pass through.

#include <dlfcn.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <unistd.h>

namespace {

using RenameFunction = int (*)(const char*, const char*);

struct Trigger {
  int signal = 0;
  std::string name;
  bool before = true;
};

bool parseTrigger(Trigger& trigger) {
  const char* text = std::getenv("SWATH_TEST_SIGNAL_AT_RENAME");
  if (text == nullptr) return false;
  const std::string spec(text);
  const auto first = spec.find(':');
  const auto last = spec.rfind(':');
  if (first == std::string::npos || last == first) return false;
  const std::string signal = spec.substr(0, first);
  trigger.name = spec.substr(first + 1, last - first - 1);
  const std::string when = spec.substr(last + 1);
  if (signal == "INT") trigger.signal = SIGINT;
  if (signal == "TERM") trigger.signal = SIGTERM;
  if (signal == "HUP") trigger.signal = SIGHUP;
  trigger.before = when == "before";
  return trigger.signal != 0 && !trigger.name.empty() && (when == "before" || when == "after");
}

bool targetIs(const char* path, const std::string& name) {
  const char* slash = std::strrchr(path, '/');
  return name == (slash == nullptr ? path : slash + 1);
}

bool stillPending(int signal) {
  sigset_t pending;
  sigemptyset(&pending);
  sigpending(&pending);
  return sigismember(&pending, signal) == 1;
}

/// Sends the signal and returns once another thread has taken it (at most 5 s), then leaves
/// that thread a moment to reach what it does next (it then waits for the rename to finish).
void signalAndWaitUntilTaken(int signal) {
  kill(getpid(), signal);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  while (stillPending(signal) && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace

extern "C" int rename(const char* from, const char* to) {
  static const auto real = reinterpret_cast<RenameFunction>(dlsym(RTLD_NEXT, "rename"));
  static Trigger trigger;
  static const bool armed = parseTrigger(trigger);
  static std::atomic<bool> fired{false};
  if (!armed || to == nullptr || !targetIs(to, trigger.name) || fired.exchange(true)) {
    return real(from, to);
  }
  const char* signalName = trigger.signal == SIGINT ? "SIGINT" : trigger.signal == SIGTERM ? "SIGTERM" : "SIGHUP";
  std::fprintf(stderr, "signal_at_rename: %s %s the rename to %s\n", signalName,
               trigger.before ? "before" : "after", to);
  if (trigger.before) {
    signalAndWaitUntilTaken(trigger.signal);
    return real(from, to);
  }
  const int result = real(from, to);
  signalAndWaitUntilTaken(trigger.signal);
  return result;
}
