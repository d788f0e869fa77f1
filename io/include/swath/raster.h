#pragma once
/// GDAL rasters as swath's pipelines use them: a read-only reader of windows of a band into a
/// caller's buffer, and a GeoTIFF writer that writes under a temporary name in the target
/// folder and renames into place only on commit(), so that an interrupted or failed run never
/// leaves a file under the final name.
///
/// Threads. A GDAL dataset is not thread-safe: neither RasterReader nor RasterWriter may be
/// used from two threads at once (not even two const reads: GDAL's block cache mutates). The
/// intended pattern is "compute tiles in parallel, read and write under one mutex or from one
/// thread": a worker computes its tile into its own buffers, then takes the pipeline's mutex
/// to read its input window or write its output block. Reading and writing whole blocks
/// (blockSize()) is what GDAL does fastest; a window that cuts blocks costs extra decoding.
/// Opening one RasterReader per thread on the same file is also safe, and avoids the mutex
/// for reads.
///
/// Errors are swath::Error naming the file: FILE_READ on opening or reading, FILE_WRITE on
/// creating, writing, committing; INVALID_USE for a window outside the raster or a buffer of
/// the wrong size. GDAL's own message is appended; GDAL prints nothing.

#include <swath/geo_transform.h>
#include <swath/srs.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

class GDALDataset;

namespace swath {

/// A rectangle of pixels: columns [x0, x0 + width), rows [y0, y0 + height). The field names
/// are those of the engine's Tile, so a tile converts member by member.
struct RasterWindow {
  int x0 = 0;
  int y0 = 0;
  int width = 0;
  int height = 0;

  std::size_t pixelCount() const {
    return static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
};

/// A band's natural block (GDAL's GetBlockSize): tiles of a tiled GeoTIFF, strips otherwise.
struct BlockSize {
  int width = 0;
  int height = 0;
};

enum class BandType { float32, float64 };

/// Whether opening a raster insists on a spatial reference system.
enum class SrsRequirement { optional, required };

class RasterReader {
 public:
  /// Opens `path` read-only. Throws swath::Error (FILE_READ) naming the file when it does not
  /// exist or cannot be read, when GDAL does not recognise it as a raster or it has no band,
  /// and, under SrsRequirement::required, when it has no SRS (or one without an ellipsoid).
  explicit RasterReader(const std::filesystem::path& path,
                        SrsRequirement srsRequirement = SrsRequirement::optional);
  ~RasterReader();
  RasterReader(RasterReader&&) noexcept;
  RasterReader& operator=(RasterReader&&) noexcept;

  const std::filesystem::path& path() const { return path_; }
  int width() const { return width_; }
  int height() const { return height_; }
  int bandCount() const { return bandCount_; }
  /// The block size of band `band` (1-based, as in GDAL).
  BlockSize blockSize(int band = 1) const;

  /// False when the file gives none (GDAL then reports the identity, which this returns).
  bool hasGeoTransform() const { return hasGeoTransform_; }
  const GeoTransform& geoTransform() const { return geoTransform_; }

  bool hasSrs() const { return srs_.has_value(); }
  /// The SRS; throws swath::Error (FILE_READ) naming the file when it has none.
  const Srs& srs() const;

  /// The nodata value of band `band`, when it has one.
  std::optional<double> nodata(int band = 1) const;
  /// GDAL's description of band `band` ("" when none).
  std::string bandDescription(int band) const;
  /// GDAL's name of band `band`'s data type ("Float32", "Int16", ...).
  std::string bandTypeName(int band) const;

  /// Reads `window` of band `band` into `out` (row-major, window.width values a row,
  /// converted by GDAL from the band's type). `out.size()` must be window.pixelCount().
  void read(int band, const RasterWindow& window, std::span<double> out) const;
  void read(int band, const RasterWindow& window, std::span<float> out) const;

  /// The GDAL dataset, for what this class does not wrap (same threading rules).
  GDALDataset& dataset() const { return *dataset_; }

 private:
  struct Close {
    void operator()(GDALDataset* ds) const;
  };
  void readAs(int band, const RasterWindow& window, void* out, std::size_t size,
              bool asDouble) const;
  void checkBand(int band, const char* function) const;
  std::string whyReadFailed(const std::string& gdalReason) const;

  std::filesystem::path path_;
  std::optional<std::uintmax_t> openedBytes_;  ///< a plain file's size when it was opened
  std::unique_ptr<GDALDataset, Close> dataset_;
  int width_ = 0;
  int height_ = 0;
  int bandCount_ = 0;
  bool hasGeoTransform_ = false;
  GeoTransform geoTransform_;
  std::optional<Srs> srs_;
};

/// What a RasterWriter creates.
struct RasterSpec {
  int width = 0;
  int height = 0;
  /// Written when set; an image in its camera's pixels has none (GDAL then reports the
  /// identity, and hasGeoTransform() is false).
  std::optional<GeoTransform> geoTransform;
  /// Written when set. Any definition Srs::fromUserInput understands may build one.
  std::optional<Srs> srs;
  /// One entry a band; the band count is its size (at least 1). "" leaves a band undescribed.
  std::vector<std::string> bandDescriptions{""};
  BandType type = BandType::float64;
  /// The same nodata value on every band, when set.
  std::optional<double> nodata;
  /// GDAL GeoTIFF creation options "KEY=VALUE" (the CLI's -co), applied over the defaults
  /// kDefaultCreationOptions: a key given here replaces the default's value.
  std::vector<std::string> creationOptions;
  /// Threads GDAL may compress blocks with (the GeoTIFF driver's NUM_THREADS), as many as the
  /// pipeline computes with: compression is otherwise a serial cost after all the parallel
  /// work. Pixel values do not depend on it. A NUM_THREADS in creationOptions wins.
  int compressionThreads = 1;
};

/// Tiled, DEFLATE-compressed GeoTIFF, BigTIFF when an uncompressed size would pass 4 GB.
inline const std::vector<std::string> kDefaultCreationOptions = {"TILED=YES", "COMPRESS=DEFLATE",
                                                                 "BIGTIFF=IF_SAFER"};

/// The block size a RasterWriter of `spec` gets, found without a file on disk (an empty,
/// sparse GeoTIFF in GDAL's memory file system): what a part of a grid (--tile) needs to cut the
/// whole grid's blocks before it creates its own, shorter file. Throws as RasterWriter does for
/// a creation option GDAL refuses.
BlockSize blockSizeFor(const RasterSpec& spec);

class RasterWriter {
 public:
  /// Creates the GeoTIFF described by `spec` under a temporary name in finalPath's folder
  /// (".<file name>.<random>.<writer>.tmp", swath/output_file.h). Throws swath::Error
  /// (FILE_WRITE) naming finalPath when the folder does not exist or is not writable, when
  /// GDAL refuses a creation option, and (INVALID_USE) for a non-positive size or no band.
  RasterWriter(std::filesystem::path finalPath, RasterSpec spec);
  /// Without commit(): closes and deletes the temporary file; nothing appears under the final
  /// name.
  ~RasterWriter();
  RasterWriter(const RasterWriter&) = delete;
  RasterWriter& operator=(const RasterWriter&) = delete;

  const std::filesystem::path& finalPath() const { return finalPath_; }
  const std::filesystem::path& temporaryPath() const { return temporaryPath_; }
  const RasterSpec& spec() const { return spec_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  int bandCount() const { return static_cast<int>(spec_.bandDescriptions.size()); }
  /// The block size the creation options gave (256 x 256 by default): write by these.
  BlockSize blockSize() const { return blockSize_; }

  /// Writes `values` (row-major, window.width a row) into `window` of band `band` (1-based).
  /// Throws swath::Error (FILE_WRITE, e.g. disk full) naming the final path.
  void write(int band, const RasterWindow& window, std::span<const double> values);
  void write(int band, const RasterWindow& window, std::span<const float> values);

  /// Writes out of GDAL's block cache, now, every block of every band that `window` covers
  /// whole (or to the raster's edge), and frees its room there: a caller that has written all
  /// the bands of a window need not leave its blocks in the cache until commit(), which then
  /// has less to write, and memory holds the blocks in flight rather than the raster. Throws
  /// as write() does.
  void flushBlocks(const RasterWindow& window);

  /// A metadata item of the dataset (domain "" is the default one).
  void setMetadataItem(const std::string& key, const std::string& value,
                       const std::string& domain = "");

  /// Flushes, closes and renames the file to its final name (replacing a file there).
  /// Throws swath::Error (FILE_WRITE) when any of that fails; the temporary file is then
  /// removed. Calling it twice is an INVALID_USE error.
  void commit();
  bool committed() const { return committed_; }

  /// The dataset being written, for what this class does not wrap.
  GDALDataset& dataset() const;

 private:
  void writeAs(int band, const RasterWindow& window, const void* values, std::size_t size,
               bool asDouble);
  void abandon() noexcept;

  std::filesystem::path finalPath_;
  std::filesystem::path temporaryPath_;
  RasterSpec spec_;
  GDALDataset* dataset_ = nullptr;
  BlockSize blockSize_;
  bool committed_ = false;
};

}  // namespace swath
