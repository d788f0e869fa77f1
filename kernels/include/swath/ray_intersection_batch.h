#pragma once
/// Many rays meeting the surface at a height (ray_intersection.h), as one batch: from one
/// sensor (the frame camera's imageToGround, whose rays share their origin), or lines each
/// from its own origin (the line scanner's).

#include <swath/batch_summary.h>
#include <swath/ray_intersection.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

/// intersectAtHeight(surface, c, d_i, h_i) per ray d_i: points, their achieved precision (m;
/// `precisionM` may be empty) and statuses, each the one-ray face's bits. `heightsM` holds
/// one height for every ray or one per ray. At one height the rays run as SIMD lanes: closed
/// form for h = 0 or a sphere, otherwise Newton along each ray with per-lane masks (each lane
/// takes the one ray's steps); one height per ray takes the one-ray face ray by ray.
BatchSummary intersectAtHeightBatch(const RaySurface& surface, const double c[3],
                                    XyzIn directions, std::span<const double> heightsM,
                                    XyzOut points, std::span<double> precisionM,
                                    std::span<PointStatus> status);

/// intersectLineAtHeight per line c_i + s d_i, each with its own origin (the line scanner's
/// convention and sensor at each point's pose): each origin placed as placeSensor places it,
/// the one-line face's bits, precisions and statuses. At one closed-form height the lines run
/// as SIMD lanes; other heights take the one-line face, line by line.
BatchSummary intersectLinesAtHeightBatch(const RaySurface& surface, XyzIn origins,
                                         XyzIn directions, std::span<const double> heightsM,
                                         XyzOut points, std::span<double> precisionM,
                                         std::span<PointStatus> status);

}  // namespace swath
