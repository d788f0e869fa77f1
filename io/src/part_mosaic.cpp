#include <swath/part_mosaic.h>

#include <swath/error.h>
#include <swath/output_file.h>

#include <cpl_string.h>
#include <gdal_priv.h>
#include <gdal_utils.h>
#include <ogr_spatialref.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <system_error>
#include <string>

#include "gdal_support.h"

namespace swath {
namespace {

constexpr const char* kFunction = "writePartMosaic";

[[noreturn]] void refuse(const std::filesystem::path& part, const std::string& why) {
  throw Error(Error::INVALID_USE, "cannot mosaic " + part.string() + ": " + why, kFunction);
}

struct CloseDataset {
  void operator()(GDALDataset* ds) const { GDALClose(GDALDataset::ToHandle(ds)); }
};
using Dataset = std::unique_ptr<GDALDataset, CloseDataset>;

/// What must agree between parts, and where a part sits.
struct Part {
  std::filesystem::path path;
  Dataset dataset;
  std::array<double, 6> gt{};
  int width = 0, height = 0, bands = 0;
  std::vector<GDALDataType> types;
  std::vector<std::optional<double>> nodata;
  std::string srsWkt;
  long long row = 0;  // first row within the mosaic
  // From swath's metadata, when the part has it.
  std::optional<std::string> partOf;  // "I/N"
  std::optional<long long> firstRow, wholeHeight;
};

std::optional<long long> metadataNumber(GDALDataset& ds, const char* key) {
  const char* v = ds.GetMetadataItem(key);
  if (v == nullptr) return std::nullopt;
  char* end = nullptr;
  const long long n = std::strtoll(v, &end, 10);
  if (end == v || *end != '\0') return std::nullopt;
  return n;
}

Part openPart(const std::filesystem::path& path) {
  Part p;
  p.path = path;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && path.string().rfind("/vsi", 0) != 0) {
    throw Error(Error::FILE_READ, "cannot mosaic " + path.string() + ": no such file", kFunction);
  }
  detail::GdalErrorCapture errors;
  p.dataset.reset(GDALDataset::FromHandle(
      GDALOpenEx(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY, nullptr, nullptr, nullptr)));
  if (!p.dataset) {
    throw Error(Error::FILE_READ,
                "cannot mosaic " + path.string() + ": " +
                    errors.message("GDAL cannot open it as a raster"),
                kFunction);
  }
  GDALDataset& ds = *p.dataset;
  p.width = ds.GetRasterXSize();
  p.height = ds.GetRasterYSize();
  p.bands = ds.GetRasterCount();
  if (p.bands < 1) refuse(path, "it has no band");
  if (ds.GetGeoTransform(p.gt.data()) != CE_None) {
    refuse(path, "it has no geotransform, so its place in the mosaic is unknown");
  }
  if (p.gt[2] != 0.0 || p.gt[4] != 0.0 || !(p.gt[5] < 0.0) || !(p.gt[1] > 0.0)) {
    refuse(path, "its geotransform is not north-up (rotated, or rows going up)");
  }
  for (int b = 1; b <= p.bands; ++b) {
    GDALRasterBand* band = ds.GetRasterBand(b);
    p.types.push_back(band->GetRasterDataType());
    int has = 0;
    const double v = band->GetNoDataValue(&has);
    p.nodata.push_back(has ? std::optional<double>(v) : std::nullopt);
  }
  if (const OGRSpatialReference* srs = ds.GetSpatialRef()) {
    char* wkt = nullptr;
    srs->exportToWkt(&wkt);
    p.srsWkt = wkt ? wkt : "";
    CPLFree(wkt);
  }
  if (const char* v = ds.GetMetadataItem("SWATH_PART")) p.partOf = oneLine(v);
  p.firstRow = metadataNumber(ds, "SWATH_PART_FIRST_ROW");
  p.wholeHeight = metadataNumber(ds, "SWATH_WHOLE_HEIGHT");
  return p;
}

bool sameNodata(const std::optional<double>& a, const std::optional<double>& b) {
  if (a.has_value() != b.has_value()) return false;
  if (!a) return true;
  return (std::isnan(*a) && std::isnan(*b)) || *a == *b;
}

bool sameSrs(const std::string& a, const std::string& b) {
  if (a.empty() || b.empty()) return a.empty() && b.empty();
  if (a == b) return true;
  OGRSpatialReference sa, sb;
  return sa.importFromWkt(a.c_str()) == OGRERR_NONE && sb.importFromWkt(b.c_str()) == OGRERR_NONE &&
         sa.IsSame(&sb);
}

/// Every part against the first.
void checkAlike(const Part& first, const Part& p) {
  if (p.width != first.width) {
    refuse(p.path, "it is " + std::to_string(p.width) + " columns wide, " + first.path.string() +
                       " " + std::to_string(first.width));
  }
  if (p.bands != first.bands) {
    refuse(p.path, "it has " + std::to_string(p.bands) + " bands, " + first.path.string() + " " +
                       std::to_string(first.bands));
  }
  for (int b = 0; b < p.bands; ++b) {
    if (p.types[b] != first.types[b]) {
      refuse(p.path, "band " + std::to_string(b + 1) + " is " + GDALGetDataTypeName(p.types[b]) +
                         ", in " + first.path.string() + " " + GDALGetDataTypeName(first.types[b]));
    }
    if (!sameNodata(p.nodata[b], first.nodata[b])) {
      refuse(p.path, "band " + std::to_string(b + 1) + "'s nodata is not that of " +
                         first.path.string());
    }
  }
  if (!sameSrs(p.srsWkt, first.srsWkt)) {
    refuse(p.path, "its SRS is not that of " + first.path.string());
  }
  const double tolerance = 1e-9 * std::max(1.0, std::abs(first.gt[1]));
  if (std::abs(p.gt[1] - first.gt[1]) > tolerance || std::abs(p.gt[5] - first.gt[5]) > tolerance) {
    refuse(p.path, "its pixel size is not that of " + first.path.string());
  }
  if (std::abs(p.gt[0] - first.gt[0]) > 1e-6 * std::abs(first.gt[1])) {
    refuse(p.path, "its columns do not line up with " + first.path.string() +
                       " (another origin x)");
  }
}

/// swath's own record of the split: every part of one split of one height, each once, all there.
void checkSplit(std::vector<Part>& parts) {
  const bool any = std::any_of(parts.begin(), parts.end(), [](const Part& p) { return p.partOf.has_value(); });
  if (!any) return;
  const Part& first = parts.front();
  for (const Part& p : parts) {
    if (!p.partOf || !p.firstRow || !p.wholeHeight) {
      refuse(p.path, "it is not a part written by swath --tile, unlike " +
                         std::find_if(parts.begin(), parts.end(),
                                      [](const Part& q) { return q.partOf.has_value(); })
                             ->path.string());
    }
  }
  const std::string& split = *first.partOf;
  const std::size_t slash = split.find('/');
  const long long count = slash == std::string::npos ? -1 : std::atoll(split.c_str() + slash + 1);
  for (const Part& p : parts) {
    const std::string& mine = *p.partOf;
    const std::size_t s = mine.find('/');
    if (s == std::string::npos || std::atoll(mine.c_str() + s + 1) != count ||
        *p.wholeHeight != *first.wholeHeight) {
      refuse(p.path, "it is part " + mine + " of a grid of " + std::to_string(*p.wholeHeight) +
                         " rows, " + first.path.string() + " part " + split + " of " +
                         std::to_string(*first.wholeHeight));
    }
  }
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return *a.firstRow < *b.firstRow; });
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const long long expected = k == 0 ? 0 : *parts[k - 1].firstRow + parts[k - 1].height;
    const Part& p = parts[k];
    if (*p.firstRow < expected) {
      refuse(p.path, "its rows from " + std::to_string(*p.firstRow) + " overlap those of " +
                         parts[k - 1].path.string());
    }
    if (*p.firstRow > expected) {
      refuse(p.path, "rows " + std::to_string(expected) + " to " + std::to_string(*p.firstRow - 1) +
                         " of the " + std::to_string(*first.wholeHeight) +
                         "-row grid, before it, are in no part given (a part of " +
                         std::to_string(count) + " missing?)");
    }
  }
  const Part& last = parts.back();
  if (*last.firstRow + last.height != *first.wholeHeight) {
    refuse(last.path, "rows " + std::to_string(*last.firstRow + last.height) + " to " +
                          std::to_string(*first.wholeHeight - 1) +
                          " of the grid, after it, are in no part given (a part of " +
                          std::to_string(count) + " missing?)");
  }
  if (static_cast<long long>(parts.size()) != count) {
    refuse(last.path, std::to_string(parts.size()) + " parts given of " + std::to_string(count));
  }
}

/// The rows of the parts, from their geotransforms: stacked with neither gap nor overlap.
void checkRows(std::vector<Part>& parts) {
  std::sort(parts.begin(), parts.end(), [](const Part& a, const Part& b) { return a.gt[3] > b.gt[3]; });
  const double top = parts.front().gt[3];
  const double pixel = -parts.front().gt[5];
  for (Part& p : parts) {
    const double row = (top - p.gt[3]) / pixel;
    p.row = std::llround(row);
    if (std::abs(row - static_cast<double>(p.row)) > 1e-6) {
      refuse(p.path, "its rows do not line up with those of " + parts.front().path.string());
    }
  }
  for (std::size_t k = 1; k < parts.size(); ++k) {
    const Part& above = parts[k - 1];
    const Part& p = parts[k];
    const long long end = above.row + above.height;
    if (p.row < end) refuse(p.path, "its rows overlap those of " + above.path.string());
    if (p.row > end) {
      refuse(p.path, std::to_string(p.row - end) + " rows between it and " + above.path.string() +
                         " are in no part given (a part missing?)");
    }
  }
}

}  // namespace

PartMosaicSummary writePartMosaic(const std::filesystem::path& vrt,
                                  const std::vector<std::filesystem::path>& paths) {
  detail::ensureGdalRegistered();
  if (paths.empty()) {
    throw Error(Error::INVALID_USE, "no PART given to mosaic into " + vrt.string(), kFunction);
  }
  std::vector<Part> parts;
  parts.reserve(paths.size());
  for (const std::filesystem::path& path : paths) {
    for (const Part& p : parts) {
      std::error_code ec;
      if (std::filesystem::equivalent(p.path, path, ec)) refuse(path, "it is given twice");
    }
    parts.push_back(openPart(path));
  }
  for (const Part& p : parts) checkAlike(parts.front(), p);
  checkSplit(parts);
  checkRows(parts);

  PartMosaicSummary summary;
  summary.width = parts.front().width;
  summary.bands = parts.front().bands;
  summary.parts = static_cast<int>(parts.size());
  for (const Part& p : parts) summary.height += p.height;

  // Closed before GDALBuildVRT opens them itself, by name, as gdalbuildvrt does.
  std::vector<std::string> names;
  for (Part& p : parts) {
    names.push_back(p.path.string());
    p.dataset.reset();
  }
  CPLStringList nameList;
  for (const std::string& n : names) nameList.AddString(n.c_str());

  const std::filesystem::path temporary = temporaryPathFor(vrt);
  detail::GdalErrorCapture errors;
  int usageError = FALSE;
  GDALDatasetH out = GDALBuildVRT(temporary.c_str(), nameList.size(), nullptr, nameList.List(),
                                  nullptr, &usageError);
  bool ok = out != nullptr;
  if (out != nullptr) GDALClose(out);  // writes the VRT; a failure shows in `errors`
  if (!ok || errors.failed()) {
    const std::string why =
        describeWriteFailure(vrt, errors.message("GDALBuildVRT could not write it"));
    discardTemporary(temporary);
    throw Error(Error::FILE_WRITE, "cannot write " + vrt.string() + ": " + why, kFunction);
  }
  moveIntoPlace(temporary, vrt);
  return summary;
}

}  // namespace swath
