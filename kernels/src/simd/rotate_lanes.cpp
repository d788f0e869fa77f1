// The rotation of many vectors by one matrix (rotate_batch.h) as SIMD lanes: each output the
// scalar loop's three products summed left to right, so every target gives its bits.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/rotate_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

// No HWY_RESTRICT on the vectors: the output may be the input.
void RotateVectors(const double* r, const double* inX, const double* inY, const double* inZ,
                   double* outX, double* outY, double* outZ, PointStatus* HWY_RESTRICT status,
                   std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const Vd r0 = hn::Set(d, r[0]), r1 = hn::Set(d, r[1]), r2 = hn::Set(d, r[2]);
  const Vd r3 = hn::Set(d, r[3]), r4 = hn::Set(d, r[4]), r5 = hn::Set(d, r[5]);
  const Vd r6 = hn::Set(d, r[6]), r7 = hn::Set(d, r[7]), r8 = hn::Set(d, r[8]);
  const auto rotate = [&](Vd x, Vd y, Vd z, Vd& rx, Vd& ry, Vd& rz) {
    rx = hn::Add(hn::Add(hn::Mul(r0, x), hn::Mul(r1, y)), hn::Mul(r2, z));
    ry = hn::Add(hn::Add(hn::Mul(r3, x), hn::Mul(r4, y)), hn::Mul(r5, z));
    rz = hn::Add(hn::Add(hn::Mul(r6, x), hn::Mul(r7, y)), hn::Mul(r8, z));
  };
  const auto finite = [&](Vd a, Vd b, Vd c) {
    return hn::And(hn::And(hn::IsFinite(a), hn::IsFinite(b)), hn::IsFinite(c));
  };
  HWY_ALIGN double inputFinite[kMaxLanes];
  HWY_ALIGN double outputFinite[kMaxLanes];
  const Vd one = hn::Set(d, 1.0);
  ForEachVector(d, n, [&](std::size_t i, std::size_t count) SWATH_LANE_BODY {
    const Vd x = LoadCount(d, inX + i, count);
    const Vd y = LoadCount(d, inY + i, count);
    const Vd z = LoadCount(d, inZ + i, count);
    Vd rx, ry, rz;
    rotate(x, y, z, rx, ry, rz);
    StoreCount(d, rx, outX + i, count);
    StoreCount(d, ry, outY + i, count);
    StoreCount(d, rz, outZ + i, count);
    const auto outputOk = finite(rx, ry, rz);
    if (hn::AllTrue(d, outputOk)) {
      MarkOk(status + i, count, lanes);
      return;
    }
    // The input's finiteness from the registers: the output may have overwritten it.
    hn::Store(hn::IfThenElseZero(finite(x, y, z), one), d, inputFinite);
    hn::Store(hn::IfThenElseZero(outputOk, one), d, outputFinite);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = closedFormStatus(inputFinite[j] != 0.0, outputFinite[j] != 0.0);
    }
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(RotateVectors);

void rotateVectors(const double* rowMajor, const double* inX, const double* inY,
                   const double* inZ, double* outX, double* outY, double* outZ,
                   PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(RotateVectors)(rowMajor, inX, inY, inZ, outX, outY, outZ, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
