#pragma once
/// Outputs appear whole or not at all: every file swath writes is written under a temporary
/// name in the target folder and renamed into place once complete. The rename stays within
/// one folder, so it is atomic on a POSIX file system; a run that fails, is interrupted or is
/// cancelled leaves nothing under the final name (only, at worst after a crash or SIGKILL, a
/// hidden ".<name>.<random>.<pid>-<pid namespace>@<host>.tmp" file, which the next run that
/// writes that output on the same machine removes once its writer has ended).
///
/// Every temporary name handed out is remembered until it is moved into place or discarded,
/// so that a process ending on a signal (swath/interruption.h) removes the temporary files
/// that its threads have not removed themselves. Once the process is interrupted no output is
/// moved into place any more.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace swath {

/// ".<file name>.<16 random hex digits>.<pid>-<pid namespace>@<host>.tmp" in finalPath's
/// folder, remembered as pending until moveIntoPlace or discardTemporary. First removes the
/// temporary files of finalPath there that an ended process of this machine left (one line
/// each on stderr): a run killed by SIGKILL cannot remove its own.
std::filesystem::path temporaryPathFor(const std::filesystem::path& finalPath);

/// Renames `temporaryPath` to `finalPath`, replacing a file there, and the ".aux.xml" GDAL
/// may have put beside it with it. Throws swath::Error (FILE_WRITE) naming finalPath when the
/// rename fails or the process has been interrupted; the temporary file is then removed.
void moveIntoPlace(const std::filesystem::path& temporaryPath,
                   const std::filesystem::path& finalPath);

/// Removes a temporary file (and the ".aux.xml" GDAL may have put beside it) and forgets it;
/// once the process is interrupted it stays listed among outputsInProgress() (not written).
void discardTemporary(const std::filesystem::path& temporaryPath) noexcept;

/// Why writing `finalPath` failed, in the user's terms: "No space left on device (the disk of
/// DIR is full)" or "DIR is on a read-only file system" when its folder says so, else `detail`
/// (GDAL's or the system's own words). Call it before removing the partial file. GDAL reports a full disk in libtiff's terms ("Write error at scanline
/// 0", "Error fetching directory count"), which name neither the cause nor the folder.
std::string describeWriteFailure(const std::filesystem::path& finalPath, const std::string& detail);

/// Writes `text` to `finalPath` through a temporary file. Throws swath::Error (FILE_WRITE)
/// naming finalPath and the system's reason when the folder is missing or not writable, or
/// the disk is full.
void writeTextFile(const std::filesystem::path& finalPath, std::string_view text);

/// The final names of the outputs being written at this moment (temporary files pending).
std::vector<std::filesystem::path> outputsInProgress();

/// From now on, remembers which outputs were moved into place and which withdrawn (each final
/// name once, at its last outcome), for the line an interrupted program prints;
/// handleInterruptions() calls it. Until then nothing is kept per output, so a long-lived
/// process (a Python session writing tile after tile) does not grow with what it has written.
void keepOutputOutcomes();

/// The final names moved into place since keepOutputOutcomes(), in order: complete outputs.
std::vector<std::filesystem::path> outputsWritten();

/// Takes back an output moved into place earlier (its side-car too), for a set of outputs
/// that must appear whole or not at all; it is then among outputsWithdrawn(), no longer
/// among outputsWritten().
void withdrawOutput(const std::filesystem::path& finalPath) noexcept;

/// The outputs taken back by withdrawOutput since keepOutputOutcomes(), in order.
std::vector<std::filesystem::path> outputsWithdrawn();

/// For a process about to end on a signal: removes every pending temporary file and blocks
/// every later temporary name and rename (they wait for ever: the process ends first).
void abandonAllTemporariesForExit() noexcept;

}  // namespace swath
