#include "simd/lanes.h"

#include <swath/error.h>
#include <swath/pose_batch.h>

#include <string>

namespace swath {

void interpolatePosesBatch(const PoseEphemeris& e, std::span<const double> times, PosesOut out) {
  simd::interpolatePoses(e, times.data(), out, times.size());
}

void bodyLooksBatch(double zDirection, double focalLengthMm, std::span<const double> ux,
                    std::span<const double> uy, const double* const r[9], double* dirX,
                    double* dirY, double* dirZ) {
  if (ux.size() != uy.size()) {
    throw Error(Error::INVALID_USE,
                "bodyLooksBatch: ux and uy must have the same length (got " +
                    std::to_string(ux.size()) + " and " + std::to_string(uy.size()) + ")",
                "bodyLooksBatch");
  }
  simd::bodyLooks(zDirection, focalLengthMm, ux.data(), uy.data(), r, dirX, dirY, dirZ,
                  ux.size());
}

void interpolatePoseLooksBatch(const PoseEphemeris& e, std::span<const double> times,
                               double zDirection, double focalLengthMm,
                               std::span<const double> ux, std::span<const double> uy,
                               PoseLooksOut out) {
  if (ux.size() != times.size() || uy.size() != times.size()) {
    throw Error(Error::INVALID_USE,
                "interpolatePoseLooksBatch: times, ux and uy must have the same length (got " +
                    std::to_string(times.size()) + ", " + std::to_string(ux.size()) + " and " +
                    std::to_string(uy.size()) + ")",
                "interpolatePoseLooksBatch");
  }
  simd::interpolatePoseLooks(e, times.data(), zDirection, focalLengthMm, ux.data(), uy.data(),
                             out, times.size());
}

}  // namespace swath
