// Jitter both ways as SIMD lanes (jitter.h). A jitter depends on the line only through its
// nearest image line, so a batch of at least as many points as the image has lines first
// tabulates each line's jitter (jitterPolynomial, the scalar face's bits) and then looks each
// lane's up in that table (a load a lane, GatherByLoads); smaller batches evaluate both
// polynomials per lane, term for term as jitterPolynomial does. addJitter iterates every
// lane until it converges, a converged lane keeping its value while the others go on, so each
// point takes exactly the steps the scalar face takes; the first two steps run without asking
// whether the vector is done, four vectors side by side, and the points not converged then
// finish one by one.
#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "simd/jitter_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep

#include <hwy/highway.h>

#include "simd/lane_loops-inl.h"
#include "simd/lanes.h"
#include "thread_memo.h"

#include <swath/simd_target.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {

/// The index of the image line nearest to `line` (halves away from zero, as std::round),
/// clamped to [0, lines - 1], `lastLine` being lines (below 2^31), as a double (a whole
/// number); `nanIndex` for a NaN line.
HWY_INLINE Vd NearestLineIndex(Dd d, Vd lastLine, Vd nanIndex, Vd line) {
  const Vd one = hn::Set(d, 1.0);
  const Vd whole = hn::Trunc(line);
  // x - trunc(x) is exact, so this rounds halves exactly as std::round does for x >= 0. A
  // negative x is clamped to 1 either way: trunc(x) <= 0 where std::round gives <= 0, and
  // rounding it up instead of away from zero changes nothing the clamp lets through.
  const auto roundUp = hn::Ge(hn::Sub(line, whole), hn::Set(d, 0.5));
  const Vd nearest = hn::Add(whole, hn::IfThenElseZero(roundUp, one));
  const Vd index = hn::Sub(hn::Min(hn::Max(nearest, one), lastLine), one);
  return hn::IfThenElse(hn::IsNaN(line), nanIndex, index);
}

/// NearestLineIndex for one line, the same operations (the same value).
inline double NearestLineIndexOne(double lastLine, double nanIndex, double line) {
  if (std::isnan(line)) return nanIndex;
  const double whole = std::trunc(line);
  const double nearest = whole + ((line - whole) >= 0.5 ? 1.0 : 0.0);
  return std::min(std::max(nearest, 1.0), lastLine) - 1.0;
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

/// table[index] per lane (whole numbers below 2^31), by one scalar load a lane: the indices
/// as 32-bit integers (AVX2 converts doubles to them in one instruction, to 64-bit ones not at
/// all) through memory, and g++ loads the lanes into place (vmovsd, vmovhpd, vinsertf128 on
/// AVX2). On the AMD EPYC measured, add_jitter's batch ran 11 % faster so than with AVX2's
/// gathers (microcoded there); the same values.
HWY_INLINE Vd GatherByLoads(Dd d, const double* table, Vd index) {
  const hn::Rebind<std::int32_t, Dd> di32;
  HWY_ALIGN std::int32_t at[kMaxLanes];
  HWY_ALIGN double v[kMaxLanes];
  hn::Store(hn::DemoteTo(di32, index), di32, at);
  for (std::size_t k = 0; k < hn::Lanes(d); ++k) v[k] = table[at[k]];
  return hn::Load(d, v);
}

/// Each lane's jitter from the polynomials at its exposure time (lineExposureTime: NaN for
/// a NaN line).
struct PolynomialJitter {
  const JitterParams& p;
  Vd lastLine;

  /// A NaN line's time is NaN (At), read from line 0.
  HWY_INLINE Vd Index(Dd d, Vd line) const {
    return NearestLineIndex(d, lastLine, hn::Zero(d), line);
  }

  HWY_INLINE void At(Dd d, Vd index, hn::Mask<Dd> nan, Vd& lineJitter, Vd& sampleJitter) const {
    const Vd time = GatherByLoads(d, p.lineTimes.data(), index);
    const Vd t = hn::IfThenElse(nan, hn::Set(d, std::numeric_limits<double>::quiet_NaN()), time);
    lineJitter = Polynomial(d, p.lineCoeffs, t);
    sampleJitter = Polynomial(d, p.sampleCoeffs, t);
  }

  /// Index and At for one line: the scalar face's (jitter.h), the same values.
  HWY_INLINE void One(double line, double& lineJitter, double& sampleJitter) const {
    const double t = lineExposureTime(p.lineTimes, line);
    lineJitter = jitterPolynomial(p.lineCoeffs, t);
    sampleJitter = jitterPolynomial(p.sampleCoeffs, t);
  }
};

/// Each lane's jitter from the table of every line's jitter; a NaN line takes the
/// polynomials' value at a NaN time (the table's entry after the last line's, so that no
/// lane needs a select). (A line's two values side by side in one array, and 16-byte loads
/// of such pairs regrouped by shuffles instead of gathers, measured no better than the
/// gathers on AVX2.)
struct TabledJitter {
  const JitterTable& table;
  Vd lastLine;

  /// A NaN line's jitter is the table's entry after the last line's.
  HWY_INLINE Vd Index(Dd d, Vd line) const {
    return NearestLineIndex(d, lastLine, lastLine, line);
  }

  HWY_INLINE void At(Dd d, Vd index, hn::Mask<Dd>, Vd& lineJitter, Vd& sampleJitter) const {
    lineJitter = GatherByLoads(d, table.line, index);
    sampleJitter = GatherByLoads(d, table.sample, index);
  }

  /// Index and At for one line.
  HWY_INLINE void One(double line, double& lineJitter, double& sampleJitter) const {
    const double last = hn::GetLane(lastLine);
    const auto k = static_cast<std::size_t>(NearestLineIndexOne(last, last, line));
    lineJitter = table.line[k];
    sampleJitter = table.sample[k];
  }
};

template <class Jitter>
HWY_INLINE void RemoveJitterLanes(Dd d, const Jitter& jitter, Vd l, Vd s, Vd& rl, Vd& rs) {
  Vd jl, js;
  jitter.At(d, jitter.Index(d, l), hn::IsNaN(l), jl, js);
  rl = hn::Sub(l, jl);
  rs = hn::Sub(s, js);
}

template <class Jitter>
void RemoveJitterWith(const Jitter& jitter, const double* line, const double* sample,
                      double* outLine, double* outSample, PointStatus* status, std::size_t n) {
  const Dd d;
  MapTwoToTwo(line, sample, outLine, outSample, status, n, [&](Vd l, Vd s, Vd& rl, Vd& rs) {
    RemoveJitterLanes(d, jitter, l, s, rl, rs);
  });
}

void RemoveJitter(const JitterParams& p, const JitterTable* table, const double* line,
                  const double* sample, double* outLine, double* outSample, PointStatus* status,
                  std::size_t n) {
  const Dd d;
  const Vd lastLine = hn::Set(d, static_cast<double>(p.lineTimes.size()));
  if (table != nullptr) {
    RemoveJitterWith(TabledJitter{*table, lastLine}, line, sample, outLine, outSample, status, n);
  } else {
    RemoveJitterWith(PolynomialJitter{p, lastLine}, line, sample, outLine, outSample, status, n);
  }
}

/// One step of addJitterPoint per lane, given the current iterate's jitter: the test, then
/// the next iterate where the lane has not converged (a converged lane keeps its iterate).
HWY_INLINE void AddJitterStep(Vd tolerance, Vd line, Vd sample, Vd jl, Vd js, Vd& currentLine,
                              Vd& currentSample, hn::Mask<Dd>& converged) {
  const Vd dl = hn::Sub(currentLine, jl);
  const Vd ds = hn::Sub(currentSample, js);
  const auto close = hn::And(hn::Lt(hn::Abs(hn::Sub(dl, line)), tolerance),
                             hn::Lt(hn::Abs(hn::Sub(ds, sample)), tolerance));
  converged = hn::Or(converged, close);
  currentLine = hn::IfThenElse(converged, currentLine, hn::Sub(hn::Add(line, currentLine), dl));
  currentSample =
      hn::IfThenElse(converged, currentSample, hn::Sub(hn::Add(sample, currentSample), ds));
}

/// Steps taken before asking whether every lane has converged. A point's jitter depends on
/// its nearest line only, so it converges at the second test unless its first step crossed a
/// half line (about as often as the jitter's size in lines: a quarter of the points on the
/// bench's image), then at the third unless the second crossed one again (the jitter changes
/// by about 1e-3 line from one line to the next). Steps past a lane's convergence leave it as
/// it is, so the count changes no value, only the work: measured on AVX2, two (then the
/// points that changed line one by one; before, the checked loop for their vectors) beat
/// three and one.
inline constexpr int kUncheckedSteps = 2;

/// addJitterPoint per lane for K vectors at once (used for the batch's last vectors, K = 1:
/// AddJitterWith's groups finish their late points one by one); converged[k] says which lanes
/// reached the tolerance. The unchecked steps run the K vectors' chains side by side (each
/// step waits on the previous one's nearest line and look-up: one vector alone is
/// latency-bound); then each vector goes on alone, where an iterate whose lanes all keep their
/// nearest line (and none is NaN) keeps its jitter: the same values, without looking them up
/// again.
template <std::size_t K, class Jitter>
HWY_INLINE void AddJitterLanes(Dd d, const Jitter& jitter, Vd tolerance, int maxIts,
                               const Vd* line, const Vd* sample, Vd* currentLine,
                               Vd* currentSample, hn::Mask<Dd>* converged) {
  Vd jl[K], js[K];
  for (std::size_t k = 0; k < K; ++k) {
    jl[k] = js[k] = hn::Zero(d);
    currentLine[k] = line[k];
    currentSample[k] = sample[k];
    converged[k] = hn::FirstN(d, 0);
  }
  const int unchecked = std::min(maxIts, kUncheckedSteps);
  for (int iteration = 0; iteration < unchecked; ++iteration) {
    for (std::size_t k = 0; k < K; ++k) {
      jitter.At(d, jitter.Index(d, currentLine[k]), hn::IsNaN(currentLine[k]), jl[k], js[k]);
      AddJitterStep(tolerance, line[k], sample[k], jl[k], js[k], currentLine[k],
                    currentSample[k], converged[k]);
    }
  }
  for (std::size_t k = 0; k < K; ++k) {
    Vd heldIndex = hn::Zero(d);
    bool held = false;  // jl, js are the jitter of heldIndex, no lane NaN
    for (int iteration = unchecked; iteration < maxIts && !hn::AllTrue(d, converged[k]);
         ++iteration) {
      const Vd index = jitter.Index(d, currentLine[k]);
      const auto nan = hn::IsNaN(currentLine[k]);
      if (!held || !hn::AllTrue(d, hn::Eq(index, heldIndex)) || !hn::AllFalse(d, nan)) {
        jitter.At(d, index, nan, jl[k], js[k]);
        heldIndex = index;
        held = hn::AllFalse(d, nan);
      }
      AddJitterStep(tolerance, line[k], sample[k], jl[k], js[k], currentLine[k],
                    currentSample[k], converged[k]);
    }
  }
}

/// Vectors whose chains run side by side (AddJitterLanes).
inline constexpr std::size_t kInterleavedVectors = 4;

/// Points left to finish one by one, at most (AddJitterWith).
inline constexpr std::size_t kPendingPoints = 512;

/// AddJitterStep for one point not yet converged; returns whether it converges here (then
/// its iterate stays as it was).
HWY_INLINE bool AddJitterStepOne(double tolerance, double line, double sample, double jl,
                                 double js, double& currentLine, double& currentSample) {
  const double dl = currentLine - jl;
  const double ds = currentSample - js;
  if (std::abs(dl - line) < tolerance && std::abs(ds - sample) < tolerance) return true;
  currentLine = (line + currentLine) - dl;
  currentSample = (sample + currentSample) - ds;
  return false;
}

template <class Jitter>
void AddJitterWith(const Jitter& jitter, const double* line, const double* sample,
                   double tolerance, int maxIts, double* outLine, double* outSample,
                   PointStatus* status, std::size_t n) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  const Vd tol = hn::Set(d, tolerance);
  const Vd one = hn::Set(d, 1.0);
  HWY_ALIGN double convergedFlags[kMaxLanes];
  // Stores the vector of points [i, i + count) and their statuses.
  const auto finish = [&](std::size_t i, std::size_t count, Vd l, Vd s, Vd jl, Vd js,
                          hn::Mask<Dd> converged) {
    const bool full = count == lanes;
    StoreCount(d, jl, outLine + i, count);
    StoreCount(d, js, outSample + i, count);
    const auto finite = hn::And(hn::IsFinite(l), hn::IsFinite(s));
    if (full && hn::AllTrue(d, hn::And(converged, finite))) {
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + i), 0, lanes * sizeof(PointStatus));
      return;
    }
    hn::Store(hn::IfThenElseZero(converged, one), d, convergedFlags);
    for (std::size_t j = 0; j < count; ++j) {
      status[i + j] = !finite2(line[i + j], sample[i + j]) ? PointStatus::invalidInput
                      : convergedFlags[j] != 0.0         ? PointStatus::ok
                                                         : PointStatus::notConverged;
    }
  };
  constexpr std::size_t K = kInterleavedVectors;
  const int unchecked = std::min(maxIts, kUncheckedSteps);
  // Points with a lane not converged after the unchecked steps (a quarter of the bench's:
  // those whose first step crossed a half line), finished one by one from their outputs so
  // far (AddJitterStepOne): independent points, where a vector's further steps were one
  // chain behind a branch that went either way (about 7 in 10 of the bench's vectors).
  std::size_t pendingAt[kPendingPoints];
  std::size_t pending = 0;
  const auto finishPending = [&] {
    for (std::size_t k = 0; k < pending; ++k) {
      const std::size_t j = pendingAt[k];
      const double l = line[j], s = sample[j];
      double cl = outLine[j], cs = outSample[j];
      bool converged = false;
      for (int iteration = unchecked; iteration < maxIts && !converged; ++iteration) {
        double jl, js;
        jitter.One(cl, jl, js);
        converged = AddJitterStepOne(tolerance, l, s, jl, js, cl, cs);
      }
      outLine[j] = cl;
      outSample[j] = cs;
      status[j] = !finite2(l, s) ? PointStatus::invalidInput
                  : converged    ? PointStatus::ok
                                 : PointStatus::notConverged;
    }
    pending = 0;
  };
  std::size_t i = 0;
  for (; i + K * lanes <= n; i += K * lanes) {
    Vd l[K], s[K], cl[K], cs[K];
    hn::Mask<Dd> converged[K];
    for (std::size_t k = 0; k < K; ++k) {
      l[k] = hn::LoadU(d, line + i + k * lanes);
      s[k] = hn::LoadU(d, sample + i + k * lanes);
      cl[k] = l[k];
      cs[k] = s[k];
      converged[k] = hn::FirstN(d, 0);
    }
    for (int iteration = 0; iteration < unchecked; ++iteration) {
      for (std::size_t k = 0; k < K; ++k) {
        Vd jl, js;
        jitter.At(d, jitter.Index(d, cl[k]), hn::IsNaN(cl[k]), jl, js);
        AddJitterStep(tol, l[k], s[k], jl, js, cl[k], cs[k], converged[k]);
      }
    }
    // Every lane's outputs and status ok; a lane not converged (or not finite: such a lane
    // never converges) joins the pending points, without a branch, whose finish overwrites.
    for (std::size_t k = 0; k < K; ++k) {
      const std::size_t at = i + k * lanes;
      hn::StoreU(cl[k], d, outLine + at);
      hn::StoreU(cs[k], d, outSample + at);
      static_assert(static_cast<int>(PointStatus::ok) == 0);
      std::memset(static_cast<void*>(status + at), 0, lanes * sizeof(PointStatus));
      const auto done = hn::And(converged[k], hn::And(hn::IsFinite(l[k]), hn::IsFinite(s[k])));
      std::uint8_t bits[kMaxLanes / 8] = {};
      hn::StoreMaskBits(d, hn::Not(done), bits);
      for (std::size_t p = 0; p < lanes; ++p) {
        pendingAt[pending] = at + p;
        pending += (bits[p / 8] >> (p % 8)) & 1u;
      }
    }
    if (pending + K * lanes > kPendingPoints) finishPending();
  }
  finishPending();
  for (; i < n; i += lanes) {
    const std::size_t count = std::min(lanes, n - i);
    const Vd l = count == lanes ? hn::LoadU(d, line + i) : LoadPadded(d, line + i, count);
    const Vd s = count == lanes ? hn::LoadU(d, sample + i) : LoadPadded(d, sample + i, count);
    Vd jl, js;
    hn::Mask<Dd> converged;
    AddJitterLanes<1>(d, jitter, tol, maxIts, &l, &s, &jl, &js, &converged);
    finish(i, count, l, s, jl, js, converged);
  }
}

void AddJitter(const JitterParams& p, const JitterTable* table, const double* line,
               const double* sample, double tolerance, int maxIts, double* outLine,
               double* outSample, PointStatus* status, std::size_t n) {
  const Dd d;
  const Vd lastLine = hn::Set(d, static_cast<double>(p.lineTimes.size()));
  if (table != nullptr) {
    AddJitterWith(TabledJitter{*table, lastLine}, line, sample, tolerance, maxIts, outLine,
                  outSample, status, n);
  } else {
    AddJitterWith(PolynomialJitter{p, lastLine}, line, sample, tolerance, maxIts, outLine,
                  outSample, status, n);
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace swath::simd {

HWY_EXPORT(RemoveJitter);
HWY_EXPORT(AddJitter);

namespace {

/// Every line's jitter, when a batch of `n` points is worth it: tabulating costs one
/// polynomial per line, each point saves one (remove) or several (add). The thread keeps the
/// table for its next batch over the same polynomials and lines (thread_memo.h).
class JitterTableFor {
 public:
  JitterTableFor(const JitterParams& p, std::size_t n) {
    const std::size_t lines = p.lineTimes.size();
    if (n < lines) return;
    thread_local ThreadMemo<std::vector<double>> memo;
    const std::vector<double>& values =
        memo.get({p.lineCoeffs, p.sampleCoeffs, p.lineTimes}, 2 * (lines + 1), unkept_,
                 [&](std::vector<double>& table) { Tabulate(p, table); });
    table_ = JitterTable{values.data(), values.data() + lines + 1};
    tabled_ = true;
  }

  /// The table, or nullptr when the batch is too small for one.
  const JitterTable* get() const { return tabled_ ? &table_ : nullptr; }

 private:
  /// Each line's jitter, then the polynomials' value at a NaN time: line jitters, then sample
  /// jitters, lines + 1 of each.
  static void Tabulate(const JitterParams& p, std::vector<double>& values) {
    const std::size_t lines = p.lineTimes.size();
    values.resize(2 * (lines + 1));
    double* line = values.data();
    double* sample = line + lines + 1;
    for (std::size_t i = 0; i < lines; ++i) {
      line[i] = jitterPolynomial(p.lineCoeffs, p.lineTimes[i]);
      sample[i] = jitterPolynomial(p.sampleCoeffs, p.lineTimes[i]);
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    line[lines] = jitterPolynomial(p.lineCoeffs, nan);
    sample[lines] = jitterPolynomial(p.sampleCoeffs, nan);
  }

  std::vector<double> unkept_;
  JitterTable table_{};
  bool tabled_ = false;
};

}  // namespace

void removeJitter(const JitterParams& p, const double* line, const double* sample,
                  double* outLine, double* outSample, PointStatus* status, std::size_t n) {
  applySimdEnvironment();
  const JitterTableFor table(p, n);
  HWY_DYNAMIC_DISPATCH(RemoveJitter)(p, table.get(), line, sample, outLine, outSample, status,
                                     n);
}

void addJitter(const JitterParams& p, const double* line, const double* sample, double tolerance,
               int maxIts, double* outLine, double* outSample, PointStatus* status,
               std::size_t n) {
  applySimdEnvironment();
  const JitterTableFor table(p, n);
  HWY_DYNAMIC_DISPATCH(AddJitter)(p, table.get(), line, sample, tolerance, maxIts, outLine,
                                  outSample, status, n);
}

}  // namespace swath::simd
#endif  // HWY_ONCE
