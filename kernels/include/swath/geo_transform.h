#pragma once
/// A GDAL geotransform, all six terms, and its inverse: the per-point formulas behind the
/// seed's pixelToMeter and meterToPixel, shared with the batch face.
///
/// GDAL's affine map from a raster position to map coordinates (GDAL data model,
/// "Affine GeoTransform"):
///   x = gt[0] + sample * gt[1] + line * gt[2]
///   y = gt[3] + sample * gt[4] + line * gt[5]
/// where (sample, line) = (0, 0) is the top-left corner of the top-left pixel. For a north-up
/// raster gt[2] = gt[4] = 0; the reference ignores those two rotation terms (QUIRKS U14), swath
/// uses them, which changes nothing for north-up rasters.

#include <span>

namespace swath {

/// The six terms of a GDAL geotransform under their meaning.
struct GeoTransform {
  double originX = 0.0;         ///< gt[0]: x of the raster's top-left corner
  double pixelWidth = 1.0;      ///< gt[1]: x per sample
  double rowRotation = 0.0;     ///< gt[2]: x per line
  double originY = 0.0;         ///< gt[3]: y of the raster's top-left corner
  double columnRotation = 0.0;  ///< gt[4]: y per sample
  double pixelHeight = -1.0;    ///< gt[5]: y per line (negative for north-up)

  /// From GDAL's array order gt[0..5].
  static GeoTransform fromGdal(std::span<const double, 6> gt) {
    return GeoTransform{gt[0], gt[1], gt[2], gt[3], gt[4], gt[5]};
  }
};

/// The inverse map, computed once by invertGeoTransform: (sample, line) from (x, y).
struct GeoTransformInverse {
  double originX = 0.0;
  double originY = 0.0;
  double sampleFromX = 1.0, sampleFromY = 0.0;
  double lineFromX = 0.0, lineFromY = -1.0;
};

/// The inverse of `gt`. Throws swath::Error (ILLEGAL_MATH_OPERATION) when a term is not finite
/// or the determinant gt[1] * gt[5] - gt[2] * gt[4] is zero, or so small against its two
/// products (|det| <= 4 eps (|gt[1] gt[5]| + |gt[2] gt[4]|)) that not even its sign is known:
/// no pixel then corresponds to a map point. A north-up transform is inverted term by term
/// (1 / gt[1], 1 / gt[5]) as GDAL's GDALInvGeoTransform does, for the best-rounded inverse.
GeoTransformInverse invertGeoTransform(const GeoTransform& gt);

/// Map coordinates (x, y) of raster position (line, sample).
inline void mapFromPixel(const GeoTransform& gt, double line, double sample, double& x,
                         double& y) {
  x = gt.originX + sample * gt.pixelWidth + line * gt.rowRotation;
  y = gt.originY + sample * gt.columnRotation + line * gt.pixelHeight;
}

/// Raster position (line, sample) of map coordinates (x, y).
inline void pixelFromMap(const GeoTransformInverse& inv, double x, double y, double& line,
                         double& sample) {
  const double dx = x - inv.originX;
  const double dy = y - inv.originY;
  sample = inv.sampleFromX * dx + inv.sampleFromY * dy;
  line = inv.lineFromX * dx + inv.lineFromY * dy;
}

}  // namespace swath
