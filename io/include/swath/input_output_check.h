#pragma once
/// Inputs are never overwritten. Before a command writes anything it hands its inputs and
/// outputs to refuseOutputsThatAreInputs(), which refuses an output that is one of the inputs
/// (as GDAL's own tools do): the same path, another spelling of it (./a/../dem.tif), a
/// symbolic or hard link to it (same device and inode), or a file a raster input reads (the
/// sources of a VRT, its side-car files: GDAL's GetFileList). Two outputs that are one file are
/// refused too. The line names both files.

#include <filesystem>
#include <string>
#include <vector>

namespace swath {

/// A file on the command line and how the user knows it ("the ISD", "DEM", "--preview").
struct CommandFile {
  std::string role;
  std::filesystem::path path;
  /// A raster input: the files GDAL reads to open it count as inputs too.
  bool raster = false;
};

/// Throws swath::Error (INVALID_USE) naming the output and the input it would overwrite, or the
/// two outputs that are one file. Inputs that do not exist are left to the command to report.
void refuseOutputsThatAreInputs(const std::vector<CommandFile>& inputs,
                                const std::vector<CommandFile>& outputs);

/// True when `a` and `b` name one file: the same device and inode when both exist, else the
/// same absolute path once every symbolic link of its folders is resolved.
bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace swath
