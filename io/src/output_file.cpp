#include <swath/output_file.h>

#include <swath/error.h>
#include <swath/interruption.h>
#include <swath/progress.h>

#include "stale_temporaries.h"

#include <array>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <iostream>
#include <map>
#include <mutex>
#include <random>
#include <string>
#include <system_error>
#include <sys/statvfs.h>
#include <thread>

namespace swath {

namespace {

/// Temporary path -> final path of every output being written. Leaked on purpose: the
/// interruption watcher may use it while static destructors run at exit.
struct PendingOutputs {
  std::mutex mutex;
  std::map<std::filesystem::path, std::filesystem::path> byTemporary;
  bool keepOutcomes = false;
  std::vector<std::filesystem::path> written;
  std::vector<std::filesystem::path> withdrawn;
};

PendingOutputs& pending() {
  static auto* outputs = new PendingOutputs;
  return *outputs;
}

std::filesystem::path auxPathOf(const std::filesystem::path& path) {
  return std::filesystem::path(path.string() + ".aux.xml");
}

void removeQuietly(const std::filesystem::path& temporaryPath) noexcept {
  std::error_code ignored;
  std::filesystem::remove(temporaryPath, ignored);
  std::filesystem::remove(auxPathOf(temporaryPath), ignored);
}

}  // namespace

std::filesystem::path temporaryPathFor(const std::filesystem::path& finalPath) {
  // What a killed earlier run of this output left here goes first (said on stderr: swath
  // removes only files of its own naming, and says so).
  for (const std::filesystem::path& stale : detail::removeStaleTemporaries(finalPath)) {
    std::cerr << (terminalBarLineOpen() ? "\n" : "") << "swath: removed " << stale.string()
              << ", left by an earlier run of this machine that was killed\n";
  }
  std::random_device device;
  const unsigned long long token = (static_cast<unsigned long long>(device()) << 32) ^ device();
  std::array<char, 17> hex{};
  std::snprintf(hex.data(), hex.size(), "%016llx", token);
  // Appended piece by piece: g++ 12 warns falsely (-Wrestrict) on "." + std::string&&.
  std::string name(".");
  name.append(finalPath.filename().string())
      .append(".")
      .append(hex.data())
      .append(".")
      .append(detail::temporaryOwnerTag())
      .append(".tmp");
  std::filesystem::path temporary = finalPath.parent_path() / name;
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  outputs.byTemporary[temporary] = finalPath;
  return temporary;
}

void moveIntoPlace(const std::filesystem::path& temporaryPath,
                   const std::filesystem::path& finalPath) {
  PendingOutputs& outputs = pending();
  std::error_code ec;
  int signal = 0;
  {
    // Under the lock, so that an interruption either finds this output pending (and removes
    // it) or complete under its final name, never half-way.
    std::lock_guard lock(outputs.mutex);
    signal = interruptionSignal();
    if (signal == 0) {
      outputs.byTemporary.erase(temporaryPath);
      std::filesystem::rename(temporaryPath, finalPath, ec);
      // The side-car in the same critical section: an interruption leaves no temporary
      // ".aux.xml" behind, and the output is complete with its side-car or absent.
      std::error_code auxError;
      if (!ec && std::filesystem::exists(auxPathOf(temporaryPath), auxError)) {
        std::filesystem::rename(auxPathOf(temporaryPath), auxPathOf(finalPath), auxError);
        if (auxError) std::filesystem::remove(auxPathOf(temporaryPath), auxError);
      }
      if (!ec && outputs.keepOutcomes) {
        std::erase(outputs.withdrawn, finalPath);
        std::erase(outputs.written, finalPath);
        outputs.written.push_back(finalPath);
      }
    }
  }
  if (signal != 0) {
    // A run that is stopping publishes nothing more; the output stays listed as pending, so
    // that the interruption's line names it.
    removeQuietly(temporaryPath);
    throw Error(Error::FILE_WRITE,
                "writing " + finalPath.string() + " was interrupted by " + signalName(signal),
                "moveIntoPlace");
  }
  if (ec) {
    removeQuietly(temporaryPath);
    throw Error(Error::FILE_WRITE,
                "cannot move the output into place at " + finalPath.string() + ": " + ec.message(),
                "moveIntoPlace");
  }
}

void discardTemporary(const std::filesystem::path& temporaryPath) noexcept {
  removeQuietly(temporaryPath);
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  // Once interrupted, an output given up by the work's unwinding stays listed (its file gone):
  // the interruption's line names it as not written, even if the line's record of the outputs
  // in progress is taken after this (the signal is stored first, then the record).
  if (interruptionSignal() == 0) outputs.byTemporary.erase(temporaryPath);
}

std::string describeWriteFailure(const std::filesystem::path& finalPath,
                                 const std::string& detail) {
  const std::filesystem::path folder =
      finalPath.parent_path().empty() ? std::filesystem::path(".") : finalPath.parent_path();
  struct statvfs fs {};
  if (statvfs(folder.c_str(), &fs) != 0) return detail;
  if ((fs.f_flag & ST_RDONLY) != 0) return folder.string() + " is on a read-only file system";
  // A write that failed with less than a megabyte left (the partial file still in place)
  // failed for want of room: the next block or strip of a GeoTIFF is larger than that.
  constexpr double kNearlyFullBytes = 1024.0 * 1024.0;
  const double freeBytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  if (freeBytes < kNearlyFullBytes || detail.find("No space left") != std::string::npos) {
    return "No space left on device (the disk of " + folder.string() + " is full)";
  }
  return detail;
}

void writeTextFile(const std::filesystem::path& finalPath, std::string_view text) {
  constexpr const char* kFunction = "writeTextFile";
  const std::filesystem::path temporary = temporaryPathFor(finalPath);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (file == nullptr) {
    const int error = errno;
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE,
                "cannot write " + finalPath.string() + ": " +
                    describeWriteFailure(finalPath, std::generic_category().message(error)),
                kFunction);
  }
  errno = 0;
  const bool written = std::fwrite(text.data(), 1, text.size(), file) == text.size();
  int error = errno;
  const bool flushed = std::fflush(file) == 0;
  if (error == 0) error = errno;
  const bool closed = std::fclose(file) == 0;
  if (error == 0) error = errno;
  if (!written || !flushed || !closed) {
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE,
                "cannot write " + finalPath.string() + ": " +
                    describeWriteFailure(finalPath, error != 0 ? std::generic_category().message(error)
                                                               : "write failed"),
                kFunction);
  }
  moveIntoPlace(temporary, finalPath);
}

std::vector<std::filesystem::path> outputsInProgress() {
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  std::vector<std::filesystem::path> finals;
  for (const auto& [temporary, final] : outputs.byTemporary) finals.push_back(final);
  return finals;
}

void keepOutputOutcomes() {
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  outputs.keepOutcomes = true;
}

std::vector<std::filesystem::path> outputsWritten() {
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  return outputs.written;
}

void withdrawOutput(const std::filesystem::path& finalPath) noexcept {
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  removeQuietly(finalPath);
  if (!outputs.keepOutcomes) return;
  std::erase(outputs.written, finalPath);
  std::erase(outputs.withdrawn, finalPath);
  outputs.withdrawn.push_back(finalPath);
}

std::vector<std::filesystem::path> outputsWithdrawn() {
  PendingOutputs& outputs = pending();
  std::lock_guard lock(outputs.mutex);
  return outputs.withdrawn;
}

void abandonAllTemporariesForExit() noexcept {
  PendingOutputs& outputs = pending();
  outputs.mutex.lock();  // never unlocked: nothing may be created or renamed after this
  for (const auto& [temporary, final] : outputs.byTemporary) removeQuietly(temporary);
  // Once more after a moment, for a file that a GDAL call was creating at the first pass.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (const auto& [temporary, final] : outputs.byTemporary) removeQuietly(temporary);
}

}  // namespace swath
