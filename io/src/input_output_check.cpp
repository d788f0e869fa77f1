#include <swath/input_output_check.h>

#include <swath/error.h>

#include <cpl_string.h>
#include <gdal_priv.h>

#include <set>
#include <string>
#include <system_error>

#include "gdal_support.h"

namespace swath {

namespace {

constexpr const char* kFunction = "refuseOutputsThatAreInputs";

/// The files GDAL lists for the raster at `path` (the file itself among them), or none when
/// GDAL cannot open it.
std::vector<std::filesystem::path> gdalFileList(const std::filesystem::path& path) {
  GDALDatasetH dataset =
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr);
  if (dataset == nullptr) return {};
  const CPLStringList list(GDALGetFileList(dataset), TRUE);
  GDALClose(dataset);
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < list.size(); ++i) files.emplace_back(list[i]);
  return files;
}

bool isVrt(const std::filesystem::path& path) {
  GDALDriverH driver = GDALIdentifyDriverEx(path.c_str(), GDAL_OF_RASTER, nullptr, nullptr);
  return driver != nullptr && std::string(GDALGetDriverShortName(driver)) == "VRT";
}

/// The files GDAL reads to open `path` (the file itself first), or just `path` when GDAL cannot
/// open it: the command then says why. A VRT's sources that are VRTs themselves are followed
/// (GDAL lists only one level), each once.
std::vector<std::filesystem::path> filesOfRaster(const std::filesystem::path& path) {
  std::vector<std::filesystem::path> files{path};
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return files;
  detail::ensureGdalRegistered();
  detail::GdalErrorCapture quiet;
  // Once each (a VRT may name a source many times, or itself through another VRT).
  std::set<std::filesystem::path> seen{std::filesystem::weakly_canonical(path, ec)};
  const auto known = [&seen](const std::filesystem::path& file) {
    std::error_code ignored;
    return !seen.insert(std::filesystem::weakly_canonical(file, ignored)).second;
  };
  std::vector<std::filesystem::path> toOpen{path};
  while (!toOpen.empty()) {
    const std::filesystem::path raster = toOpen.back();
    toOpen.pop_back();
    for (const std::filesystem::path& file : gdalFileList(raster)) {
      if (known(file)) continue;
      files.push_back(file);
      if (isVrt(file)) toOpen.push_back(file);
    }
  }
  return files;
}

std::string described(const CommandFile& file) {
  return file.role + " " + file.path.string();
}

}  // namespace

bool sameFile(const std::filesystem::path& a, const std::filesystem::path& b) {
  std::error_code ec;
  if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec)) {
    const bool same = std::filesystem::equivalent(a, b, ec);
    return !ec && same;
  }
  const std::filesystem::path canonicalA = std::filesystem::weakly_canonical(a, ec);
  if (ec) return false;
  const std::filesystem::path canonicalB = std::filesystem::weakly_canonical(b, ec);
  return !ec && canonicalA == canonicalB;
}

void refuseOutputsThatAreInputs(const std::vector<CommandFile>& inputs,
                                const std::vector<CommandFile>& outputs) {
  for (const CommandFile& input : inputs) {
    if (input.path.empty()) continue;
    const std::vector<std::filesystem::path> files =
        input.raster ? filesOfRaster(input.path) : std::vector<std::filesystem::path>{input.path};
    for (const CommandFile& output : outputs) {
      if (output.path.empty()) continue;
      for (std::size_t i = 0; i < files.size(); ++i) {
        if (!sameFile(output.path, files[i])) continue;
        const std::string what =
            i == 0 || sameFile(files[i], input.path)
                ? "is the input " + described(input)
                : "is " + files[i].string() + ", a file that the input " + described(input) +
                      " reads";
        throw Error(Error::INVALID_USE,
                    "the output " + described(output) + " " + what +
                        ": swath never overwrites an input; choose another output name",
                    kFunction);
      }
    }
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      if (outputs[i].path.empty() || outputs[j].path.empty()) continue;
      if (sameFile(outputs[i].path, outputs[j].path)) {
        throw Error(Error::INVALID_USE,
                    "the outputs " + described(outputs[i]) + " and " + described(outputs[j]) +
                        " are one file; give each its own name",
                    kFunction);
      }
    }
  }
}

}  // namespace swath
