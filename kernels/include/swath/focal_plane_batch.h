#pragma once
/// The batch face of the pixel <-> focal-plane maps (focal_plane.h): the same per-point formulas
/// over SoA arrays. Output arrays may be the input arrays (in place). A point whose result is not
/// finite gets status invalidInput (a non-finite input) or outOfDomain (degenerate detector).

#include <swath/batch_summary.h>
#include <swath/focal_plane.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

BatchSummary focalFromPixelBatch(const FocalPlaneAffine& affine, LineSampleIn pixels, XyOut focal,
                                 std::span<PointStatus> status);

BatchSummary pixelFromFocalBatch(const FocalPlaneAffine& affine, XyIn focal, LineSampleOut pixels,
                                 std::span<PointStatus> status);

}  // namespace swath
