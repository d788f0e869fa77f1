#pragma once
/// A GDAL VRT that presents an image together with its geolocation arrays (GDAL RFC 4), so
/// that `gdalwarp -geoloc image.vrt ortho.tif` orthorectifies the image with them. The VRT
/// holds every band of the image unchanged and, in its GEOLOCATION metadata domain, where the
/// longitude and latitude arrays are, their SRS, and which image pixels they sample.

#include <swath/srs.h>

#include <filesystem>

namespace swath {

/// How a geolocation array samples an image: its element (column i, row j) is the ground
/// position of image position (sample, line) = ((i + 1/2) step, (j + 1/2) step), the centre of
/// the step x step block of pixels it stands for. That is how GDAL (3.6) reads
/// GEOREFERENCING_CONVENTION=PIXEL_CENTER with zero offsets; swath's test checks it through
/// gdalwarp at step 2.
struct GeolocationLayout {
  std::filesystem::path arrays;  ///< the raster holding the arrays
  int longitudeBand = 1;
  int latitudeBand = 2;
  int step = 1;
  Srs srs;  ///< geographic: band values are its longitude and latitude, degrees
};

/// Writes `vrt` (through a temporary name) for `image` with the geolocation of `layout`. The
/// image and the arrays are referred to by absolute path, so the VRT may be moved. Throws
/// swath::Error naming the image (FILE_READ) or the VRT (FILE_WRITE).
void writeGeolocationVrt(const std::filesystem::path& image, const GeolocationLayout& layout,
                         const std::filesystem::path& vrt);

}  // namespace swath
