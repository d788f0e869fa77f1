#pragma once
/// The GeoTIFF creation options each pipeline writes its output with unless the user says
/// otherwise (-co KEY=VALUE replaces a key's value), over RasterWriter's TILED=YES
/// BIGTIFF=IF_SAFER. Chosen by measurement (bench/creation_options; the table and the run's
/// conditions in bench/results/pipelines-vm.md): every lossless codec GDAL's GeoTIFF driver
/// has (DEFLATE, ZSTD, LERC with MAX_Z_ERROR=0; with and without PREDICTOR=3) and none, each
/// output written by its own pipeline, CPU time and size compared, and every one checked to
/// give the uncompressed file's pixels bit for bit. ZSTD at level 1 costs about what no
/// compression costs (GDAL's default level 9, like DEFLATE, costs up to twice as much CPU) and
/// shrinks every output 2.5 times; the floating-point predictor shrinks the Float64 LUT and
/// geolocation arrays by another 1.5 and 1.2 times for about a fifth more CPU on the LUT, but
/// buys the Float32 orthoimage little (26 -> 22 MB for a quarter more CPU): left off there.
/// LERC with MAX_Z_ERROR=0 is out: GDAL 3.6.2 writes LUT tiles holding NaN that its own decoder
/// refuses (lerc_decode() failed).

#include <string>
#include <vector>

namespace swath {

inline const std::vector<std::string> kLutCreationOptions = {"COMPRESS=ZSTD", "ZSTD_LEVEL=1",
                                                             "PREDICTOR=3"};
inline const std::vector<std::string> kGeolocationCreationOptions = {
    "COMPRESS=ZSTD", "ZSTD_LEVEL=1", "PREDICTOR=3"};
inline const std::vector<std::string> kOrthoimageCreationOptions = {"COMPRESS=ZSTD",
                                                                    "ZSTD_LEVEL=1"};

/// `defaults` followed by `user`: RasterWriter applies them in order, so the user's win.
inline std::vector<std::string> withUserOptions(std::vector<std::string> defaults,
                                                const std::vector<std::string>& user) {
  defaults.insert(defaults.end(), user.begin(), user.end());
  return defaults;
}

}  // namespace swath
