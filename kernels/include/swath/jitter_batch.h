#pragma once
/// The batch face of removeJitter / addJitter (jitter.h) for a whole batch of image points.
/// addJitter's fixed-point iteration runs per point; a point that does not reach `tolerance`
/// within `maxIts` keeps the latest iterate (as the seed function) and gets notConverged.

#include <swath/batch_summary.h>
#include <swath/jitter.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

BatchSummary removeJitterBatch(const JitterParams& params, LineSampleIn jittered,
                               LineSampleOut dejittered, std::span<PointStatus> status);

BatchSummary addJitterBatch(const JitterParams& params, LineSampleIn image, double tolerance,
                            int maxIts, LineSampleOut jittered, std::span<PointStatus> status);

}  // namespace swath
