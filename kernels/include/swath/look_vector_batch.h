#pragma once
/// The batch face of createCameraLookVector (look_vector.h): unit camera rays of many
/// undistorted focal-plane points (mm), for one camera's zDirection and focal length.

#include <swath/batch_summary.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

BatchSummary lookFromFocalPlaneBatch(XyIn undistorted, double zDirection, double focalLengthMm,
                                     XyzOut look, std::span<PointStatus> status);

}  // namespace swath
