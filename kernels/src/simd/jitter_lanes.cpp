// Jitter both ways as SIMD lanes (jitter.h): removeJitter gathers each point's exposure time
// and evaluates both polynomials term for term as jitterPolynomial does; addJitter iterates
// every lane until it converges, a converged lane keeping its value while the others go on, so
// each point takes exactly the steps the scalar face takes.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/jitter_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"

#include <swath/simd_target.h>

#include <limits>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// lineExposureTime per lane: the time of line round(line) (halves away from zero, as
/// std::round), clamped to [1, lineTimes.size()]; NaN for a NaN line.
HWY_INLINE Vd ExposureTime(Dd d, const double* lineTimes, Vd lastLine, Vd line) {
  const hn::RebindToSigned<Dd> di;
  const Vd one = hn::Set(d, 1.0);
  const auto nan = hn::IsNaN(line);
  const Vd whole = hn::Trunc(line);
  // x - trunc(x) is exact, so this rounds halves exactly as std::round does.
  const auto roundAway = hn::Ge(hn::Abs(hn::Sub(line, whole)), hn::Set(d, 0.5));
  Vd nearest = hn::Add(whole, hn::IfThenElseZero(roundAway, hn::CopySign(one, line)));
  nearest = hn::Min(hn::Max(hn::IfThenElse(nan, one, nearest), one), lastLine);
  const auto index = hn::Sub(hn::ConvertTo(di, nearest), hn::Set(di, 1));
  const Vd t = hn::GatherIndex(d, lineTimes, index);
  return hn::IfThenElse(nan, hn::Set(d, std::numeric_limits<double>::quiet_NaN()), t);
}

/// jitterPolynomial per lane: sum of coeffs[size - k] t^k, k = 1..size, in that order.
HWY_INLINE Vd Polynomial(Dd d, std::span<const double> coeffs, Vd t) {
  Vd value = hn::Zero(d);
  Vd power = t;
  for (std::size_t k = 1; k <= coeffs.size(); ++k) {
    value = hn::Add(value, hn::Mul(hn::Set(d, coeffs[coeffs.size() - k]), power));
    power = hn::Mul(power, t);
  }
  return value;
}

HWY_INLINE void RemoveJitterLanes(Dd d, const JitterParams& p, Vd lastLine, Vd l, Vd s, Vd& rl,
                                  Vd& rs) {
  const Vd t = ExposureTime(d, p.lineTimes.data(), lastLine, l);
  rl = hn::Sub(l, Polynomial(d, p.lineCoeffs, t));
  rs = hn::Sub(s, Polynomial(d, p.sampleCoeffs, t));
}

void RemoveJitter(const JitterParams& p, const double* line, const double* sample,
                  double* outLine, double* outSample, PointStatus* status, std::size_t n) {
  const Dd d;
  const Vd lastLine = hn::Set(d, static_cast<double>(p.lineTimes.size()));
  MapTwoToTwo(line, sample, outLine, outSample, status, n, [&](Vd l, Vd s, Vd& rl, Vd& rs) {
    RemoveJitterLanes(d, p, lastLine, l, s, rl, rs);
  });
}

/// addJitterPoint per lane; `converged` says which lanes reached the tolerance.
HWY_INLINE void AddJitterLanes(Dd d, const JitterParams& p, Vd lastLine, Vd tolerance, int maxIts,
                               Vd line, Vd sample, Vd& currentLine, Vd& currentSample,
                               hn::Mask<Dd>& converged) {
  currentLine = line;
  currentSample = sample;
  converged = hn::FirstN(d, 0);
  for (int iteration = 0; iteration < maxIts && !hn::AllTrue(d, converged); ++iteration) {
    Vd dl, ds;
    RemoveJitterLanes(d, p, lastLine, currentLine, currentSample, dl, ds);
    const auto close = hn::And(hn::Lt(hn::Abs(hn::Sub(dl, line)), tolerance),
                               hn::Lt(hn::Abs(hn::Sub(ds, sample)), tolerance));
    converged = hn::Or(converged, close);
    currentLine = hn::IfThenElse(converged, currentLine, hn::Sub(hn::Add(line, currentLine), dl));
    currentSample =
        hn::IfThenElse(converged, currentSample, hn::Sub(hn::Add(sample, currentSample), ds));
  }
}

void AddJitter(const JitterParams& p, const double* line, const double* sample, double tolerance,
               int maxIts, double* outLine, double* outSample, PointStatus* status,
               std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const Vd lastLine = hn::Set(d, static_cast<double>(p.lineTimes.size()));
  const Vd tol = hn::Set(d, tolerance);
  const Vd one = hn::Set(d, 1.0);
  HWY_ALIGN double convergedFlags[kMaxLanes];
  for (std::size_t i = 0; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const bool full = count == lanes;
    const Vd l = full ? hn::LoadU(d, line + i) : LoadPadded(d, line + i, count);
    const Vd s = full ? hn::LoadU(d, sample + i) : LoadPadded(d, sample + i, count);
    Vd jl, js;
    hn::Mask<Dd> converged;
    AddJitterLanes(d, p, lastLine, tol, maxIts, l, s, jl, js, converged);
    if (full) {
      hn::StoreU(jl, d, outLine + i);
      hn::StoreU(js, d, outSample + i);
    } else {
      StorePartial(d, jl, outLine + i, count);
      StorePartial(d, js, outSample + i, count);
    }
    hn::Store(hn::IfThenElseZero(converged, one), d, convergedFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = !finite2(line[i + j], sample[i + j]) ? PointStatus::invalidInput
                      : convergedFlags[j] != 0.0         ? PointStatus::ok
                                                         : PointStatus::notConverged;
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(RemoveJitter);
HWY_EXPORT(AddJitter);

void removeJitter(const JitterParams& p, const double* line, const double* sample,
                  double* outLine, double* outSample, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(RemoveJitter)(p, line, sample, outLine, outSample, status, n);
}

void addJitter(const JitterParams& p, const double* line, const double* sample, double tolerance,
               int maxIts, double* outLine, double* outSample, PointStatus* status,
               std::size_t n) {
  applySimdEnvironment();
  HWY_DYNAMIC_DISPATCH(AddJitter)(p, line, sample, tolerance, maxIts, outLine, outSample, status,
                                  n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
