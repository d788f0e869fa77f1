// The affine batch kernels as SIMD lanes: pixel <-> focal plane (focal_plane.h) and the
// geotransform both ways (geo_transform.h), each the scalar formula term for term.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/affine_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

void FocalFromPixel(const FocalPlaneAffine& a, const double* line, const double* sample,
                    double* x, double* y, PointStatus* status, std::size_t n) {
  const Dd d;
  const DetectorParams& p = a.detector;
  const Vd sampleSumming = hn::Set(d, p.sampleSumming), startingSample = hn::Set(d, p.startingSample);
  const Vd lineSumming = hn::Set(d, p.lineSumming), startingLine = hn::Set(d, p.startingLine);
  const Vd lineOrigin = hn::Set(d, p.lineOrigin), lineOffset = hn::Set(d, p.iTransL[0]);
  const Vd sampleOrigin = hn::Set(d, p.sampleOrigin), sampleOffset = hn::Set(d, p.iTransS[0]);
  const Vd p11 = hn::Set(d, a.p11), p12 = hn::Set(d, a.p12);
  const Vd p21 = hn::Set(d, a.p21), p22 = hn::Set(d, a.p22);
  MapTwoToTwo(line, sample, x, y, status, n, [&](Vd l, Vd s, Vd& rx, Vd& ry) {
    const Vd detSample = hn::Add(hn::Mul(s, sampleSumming), startingSample);
    const Vd detLine = hn::Add(hn::Mul(l, lineSumming), startingLine);
    const Vd t1 = hn::Sub(hn::Sub(detLine, lineOrigin), lineOffset);
    const Vd t2 = hn::Sub(hn::Sub(detSample, sampleOrigin), sampleOffset);
    rx = hn::Add(hn::Mul(p11, t1), hn::Mul(p12, t2));
    ry = hn::Add(hn::Mul(p21, t1), hn::Mul(p22, t2));
  });
}

void PixelFromFocal(const FocalPlaneAffine& a, const double* x, const double* y, double* line,
                    double* sample, PointStatus* status, std::size_t n) {
  const Dd d;
  const DetectorParams& p = a.detector;
  const Vd s0 = hn::Set(d, p.iTransS[0]), s1 = hn::Set(d, p.iTransS[1]), s2 = hn::Set(d, p.iTransS[2]);
  const Vd l0 = hn::Set(d, p.iTransL[0]), l1 = hn::Set(d, p.iTransL[1]), l2 = hn::Set(d, p.iTransL[2]);
  const Vd sampleOrigin = hn::Set(d, p.sampleOrigin), startingSample = hn::Set(d, p.startingSample);
  const Vd lineOrigin = hn::Set(d, p.lineOrigin), startingLine = hn::Set(d, p.startingLine);
  const Vd sampleDivisor = hn::Set(d, a.sampleDivisor), lineDivisor = hn::Set(d, a.lineDivisor);
  // Outputs in (line, sample) order, as the batch face's view.
  MapTwoToTwo(x, y, line, sample, status, n, [&](Vd vx, Vd vy, Vd& rl, Vd& rs) {
    const Vd centredSample = hn::Add(hn::Add(s0, hn::Mul(s1, vx)), hn::Mul(s2, vy));
    const Vd centredLine = hn::Add(hn::Add(l0, hn::Mul(l1, vx)), hn::Mul(l2, vy));
    rs = hn::Div(hn::Sub(hn::Add(centredSample, sampleOrigin), startingSample), sampleDivisor);
    rl = hn::Div(hn::Sub(hn::Add(centredLine, lineOrigin), startingLine), lineDivisor);
  });
}

void MapFromPixel(const GeoTransform& gt, const double* line, const double* sample, double* x,
                  double* y, PointStatus* status, std::size_t n) {
  const Dd d;
  const Vd ox = hn::Set(d, gt.originX), pw = hn::Set(d, gt.pixelWidth), rr = hn::Set(d, gt.rowRotation);
  const Vd oy = hn::Set(d, gt.originY), cr = hn::Set(d, gt.columnRotation), ph = hn::Set(d, gt.pixelHeight);
  MapTwoToTwo(line, sample, x, y, status, n, [&](Vd l, Vd s, Vd& rx, Vd& ry) {
    rx = hn::Add(hn::Add(ox, hn::Mul(s, pw)), hn::Mul(l, rr));
    ry = hn::Add(hn::Add(oy, hn::Mul(s, cr)), hn::Mul(l, ph));
  });
}

void PixelFromMap(const GeoTransformInverse& inv, const double* x, const double* y, double* line,
                  double* sample, PointStatus* status, std::size_t n) {
  const Dd d;
  const Vd ox = hn::Set(d, inv.originX), oy = hn::Set(d, inv.originY);
  const Vd sx = hn::Set(d, inv.sampleFromX), sy = hn::Set(d, inv.sampleFromY);
  const Vd lx = hn::Set(d, inv.lineFromX), ly = hn::Set(d, inv.lineFromY);
  MapTwoToTwo(x, y, line, sample, status, n, [&](Vd vx, Vd vy, Vd& rl, Vd& rs) {
    const Vd dx = hn::Sub(vx, ox), dy = hn::Sub(vy, oy);
    rs = hn::Add(hn::Mul(sx, dx), hn::Mul(sy, dy));
    rl = hn::Add(hn::Mul(lx, dx), hn::Mul(ly, dy));
  });
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(FocalFromPixel);
HWY_EXPORT(PixelFromFocal);
HWY_EXPORT(MapFromPixel);
HWY_EXPORT(PixelFromMap);

void focalFromPixel(const FocalPlaneAffine& a, const double* line, const double* sample,
                    double* x, double* y, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(FocalFromPixel)(a, line, sample, x, y, status, n);
}
void pixelFromFocal(const FocalPlaneAffine& a, const double* x, const double* y, double* line,
                    double* sample, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(PixelFromFocal)(a, x, y, line, sample, status, n);
}
void mapFromPixel(const GeoTransform& gt, const double* line, const double* sample, double* x,
                  double* y, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(MapFromPixel)(gt, line, sample, x, y, status, n);
}
void pixelFromMap(const GeoTransformInverse& inv, const double* x, const double* y,
                  double* line, double* sample, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(PixelFromMap)(inv, x, y, line, sample, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
