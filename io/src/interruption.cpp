#include <swath/interruption.h>

#include <swath/output_file.h>
#include <swath/progress.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <mutex>
#include <pthread.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace swath {

namespace {

std::atomic<int> receivedSignal{0};
std::atomic<bool> exitClaimed{false};

/// What the line says, fixed when the signal arrives: the command and the outputs it was
/// writing at that moment. Leaked: read by whichever thread ends the process.
struct InterruptionReport {
  std::mutex mutex;
  std::string command;
  std::vector<std::filesystem::path> outputs;
};

InterruptionReport& report() {
  static auto* r = new InterruptionReport;
  return *r;
}

sigset_t interruptionSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGHUP);
  return set;
}

/// "a, b, c": each path once, in order.
std::string listOnce(const std::vector<std::filesystem::path>& paths) {
  std::vector<std::string> seen;
  std::string names;
  for (const std::filesystem::path& path : paths) {
    if (std::find(seen.begin(), seen.end(), path.string()) != seen.end()) continue;
    seen.push_back(path.string());
    names.append(names.empty() ? "" : ", ").append(path.string());
  }
  return names;
}

void recordOutputsInProgress() {
  const std::vector<std::filesystem::path> outputs = outputsInProgress();
  InterruptionReport& r = report();
  std::lock_guard lock(r.mutex);
  r.outputs = outputs;
}

/// "; written: A; not written: B, C": what a user finds complete and what not. The outputs
/// being written when the signal came, those refused since (still pending) and those taken
/// back are not written; those moved into place, before or during the signal (a rename under
/// way), are.
std::string outcomeOfOutputs() {
  const std::vector<std::filesystem::path> written = outputsWritten();
  std::vector<std::filesystem::path> notWritten;
  {
    InterruptionReport& r = report();
    std::lock_guard lock(r.mutex);
    notWritten = r.outputs;
  }
  for (const std::filesystem::path& output : outputsInProgress()) notWritten.push_back(output);
  for (const std::filesystem::path& output : outputsWithdrawn()) notWritten.push_back(output);
  std::erase_if(notWritten, [&](const std::filesystem::path& output) {
    return std::find(written.begin(), written.end(), output) != written.end();
  });
  std::string outcome;
  if (!written.empty()) outcome += "; written: " + listOnce(written);
  if (!notWritten.empty()) outcome += "; not written: " + listOnce(notWritten);
  if (outcome.empty()) outcome = "; no output was being written";
  return outcome;
}

/// Only one thread ends the process; the other waits for it to do so.
[[noreturn]] void endProcess() {
  if (exitClaimed.exchange(true)) {
    for (;;) pause();
  }
  const std::string outcome = outcomeOfOutputs();
  abandonAllTemporariesForExit();
  const int signal = receivedSignal.load();
  std::string line;
  {
    InterruptionReport& r = report();
    std::lock_guard lock(r.mutex);
    line = "swath: " + r.command + (r.command.empty() ? "" : " ") + "interrupted by " +
           signalName(signal) + outcome;
  }
  std::fflush(stdout);
  std::fprintf(stderr, "%s%s\n", terminalBarLineOpen() ? "\n" : "", line.c_str());
  std::fflush(stderr);
  _exit(128 + signal);
}

void waitForSignals(double graceS) {
  const sigset_t set = interruptionSignals();
  int signal = 0;
  while (sigwait(&set, &signal) != 0 || signal == 0) {
  }
  // The signal first: an output moved into place before the record is not listed, one
  // refused after it stays pending and is (moveIntoPlace reads the signal under the same lock).
  receivedSignal.store(signal);
  recordOutputsInProgress();
  // The work unwinds through its cancellation path meanwhile; a second signal, or the end of
  // the grace period, and this thread ends the process itself.
  const double whole = std::floor(graceS);
  const timespec grace{static_cast<std::time_t>(whole), static_cast<long>((graceS - whole) * 1e9)};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(graceS);
  while (std::chrono::steady_clock::now() < deadline) {
    if (sigtimedwait(&set, nullptr, &grace) > 0) break;
  }
  endProcess();
}

}  // namespace

void handleInterruptions(std::string command, double graceS) {
  {
    InterruptionReport& r = report();
    std::lock_guard lock(r.mutex);
    r.command = std::move(command);
  }
  keepOutputOutcomes();
  const sigset_t set = interruptionSignals();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  std::thread(waitForSignals, graceS).detach();
}

int interruptionSignal() noexcept { return receivedSignal.load(); }

std::string signalName(int signal) {
  switch (signal) {
    case SIGINT: return "SIGINT";
    case SIGTERM: return "SIGTERM";
    case SIGHUP: return "SIGHUP";
    default: return "signal " + std::to_string(signal);
  }
}

void exitInterrupted() { endProcess(); }

}  // namespace swath
