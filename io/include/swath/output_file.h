#pragma once
/// Outputs appear whole or not at all: every file swath writes is written under a temporary
/// name in the target folder and renamed into place once complete. The rename stays within
/// one folder, so it is atomic on a POSIX file system; a run that fails, is interrupted or is
/// cancelled leaves nothing under the final name (only, at worst after a crash, a hidden
/// ".<name>.<random>.tmp" file).

#include <filesystem>
#include <string_view>

namespace swath {

/// ".<file name>.<16 random hex digits>.tmp" in finalPath's folder.
std::filesystem::path temporaryPathFor(const std::filesystem::path& finalPath);

/// Renames `temporaryPath` to `finalPath`, replacing a file there. Throws swath::Error
/// (FILE_WRITE) naming finalPath when the rename fails; the temporary file is then removed.
void moveIntoPlace(const std::filesystem::path& temporaryPath,
                   const std::filesystem::path& finalPath);

/// Writes `text` to `finalPath` through a temporary file. Throws swath::Error (FILE_WRITE)
/// naming finalPath when the folder is missing or not writable, or the disk is full.
void writeTextFile(const std::filesystem::path& finalPath, std::string_view text);

}  // namespace swath
