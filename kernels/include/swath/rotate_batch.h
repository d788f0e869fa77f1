#pragma once
/// Rotation of many vectors by one rotation: a row-major 3x3 matrix, or a quaternion stored
/// (x, y, z, w) as in the sensor models' state, turned into its matrix once per batch with the
/// same formula as calculateRotationMatrixFromQuaternions (rotation_matrix.h).

#include <swath/batch_summary.h>
#include <swath/soa_views.h>

#include <array>
#include <span>

namespace swath {

/// out = R * in for each vector. `out` may be `in` (in place).
BatchSummary rotateVectorsBatch(const std::array<double, 9>& rowMajorMatrix, XyzIn in, XyzOut out,
                                std::span<PointStatus> status);

/// The same with R from quaternion `quatXyzw` (normalised first; a zero quaternion gives NaN
/// vectors and outOfDomain).
BatchSummary rotateVectorsByQuatBatch(const std::array<double, 4>& quatXyzw, XyzIn in, XyzOut out,
                                      std::span<PointStatus> status);

}  // namespace swath
