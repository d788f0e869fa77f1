#pragma once
/// The batch face of the GDAL geotransform (geo_transform.h), both ways, all six terms.

#include <swath/batch_summary.h>
#include <swath/geo_transform.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

BatchSummary mapFromPixelBatch(const GeoTransform& gt, LineSampleIn pixels, XyOut map,
                               std::span<PointStatus> status);

BatchSummary pixelFromMapBatch(const GeoTransformInverse& inverse, XyIn map, LineSampleOut pixels,
                               std::span<PointStatus> status);

}  // namespace swath
