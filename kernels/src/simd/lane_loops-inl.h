// The loop shared by the two-in, two-out closed-form lane kernels: whole vectors, then the last
// partial vector through a padded copy, with the points' statuses from the finiteness of
// inputs and outputs (batch_status.h), written in blocks so that a block with only finite
// results costs one memset. Included once per Highway target (the toggle below is Highway's
// per-target include guard).
#if defined(SWATH_SIMD_LANE_LOOPS_INL_H_) == defined(HWY_TARGET_TOGGLE)
#ifdef SWATH_SIMD_LANE_LOOPS_INL_H_
#undef SWATH_SIMD_LANE_LOOPS_INL_H_
#else
#define SWATH_SIMD_LANE_LOOPS_INL_H_
#endif

#include <swath/batch_status.h>
#include <swath/point_status.h>

#include <hwy/highway.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

HWY_BEFORE_NAMESPACE();
namespace swath::simd::HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

using Dd = hn::ScalableTag<double>;
using Vd = hn::Vec<Dd>;

/// Points per status block.
inline constexpr std::size_t kBlock = 512;
/// Room for one vector of doubles on any target.
inline constexpr std::size_t kMaxLanes = 16;

/// Loads `count` (< one vector) points into a full vector, the rest copies of the last point so
/// that padding lanes compute what a real lane does.
template <class D>
HWY_INLINE hn::Vec<D> LoadPadded(D d, const double* from, std::size_t count) {
  HWY_ALIGN double buffer[kMaxLanes];
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t j = 0; j < lanes; ++j) buffer[j] = from[std::min(j, count - 1)];
  return hn::Load(d, buffer);
}

template <class D>
HWY_INLINE void StorePartial(D d, hn::Vec<D> v, double* to, std::size_t count) {
  HWY_ALIGN double buffer[kMaxLanes];
  hn::Store(v, d, buffer);
  std::memcpy(to, buffer, count * sizeof(double));
}

/// The first `count` points of a vector from `from`: a whole vector's load, or LoadPadded for
/// the last, partial one.
template <class D>
HWY_INLINE hn::Vec<D> LoadCount(D d, const double* from, std::size_t count) {
  return count == hn::Lanes(d) ? hn::LoadU(d, from) : LoadPadded(d, from, count);
}

/// body(i, count) for the vectors of [0, n): each whole one with count == Lanes(d) (a constant
/// on fixed-width targets, so that LoadCount and StoreCount become plain loads and stores: a
/// loop of only min(lanes, n - i) kept the padded path's index arithmetic in every vector),
/// then the last, partial one. `body` is a lambda declared SWATH_LANE_BODY, so that both calls
/// inline it.
#define SWATH_LANE_BODY __attribute__((always_inline))
template <class D, class Body>
HWY_INLINE void ForEachVector(D d, std::size_t n, const Body& body) {
  const std::size_t lanes = hn::Lanes(d);
  std::size_t i = 0;
  for (; i + lanes <= n; i += lanes) body(i, lanes);
  // min: n - i is below lanes here, but g++ sees it only so (flags stored a vector at a time).
  if (i < n) body(i, std::min(n - i, lanes));
}

/// The first `count` lanes of `v` to `to`: a whole vector's store, or StorePartial.
template <class D>
HWY_INLINE void StoreCount(D d, hn::Vec<D> v, double* to, std::size_t count) {
  if (count == hn::Lanes(d)) {
    hn::StoreU(v, d, to);
  } else {
    StorePartial(d, v, to, count);
  }
}

/// Statuses [0, count) ok, for a group of `count` points of at most `whole` (a constant where
/// the caller's vector width is): a whole group's by a store of constant size (inlined), only
/// the last, partial one's by a call to memset.
HWY_INLINE void MarkOk(PointStatus* status, std::size_t count, std::size_t whole) {
  static_assert(static_cast<int>(PointStatus::ok) == 0);
  if (count == whole) {
    std::memset(static_cast<void*>(status), 0, whole * sizeof(PointStatus));
  } else {
    std::memset(static_cast<void*>(status), 0, count * sizeof(PointStatus));
  }
}

/// out0, out1 = f(in0, in1) per point; `f(a, b, r0, r1)` takes and gives vectors.
template <class F>
HWY_INLINE void MapTwoToTwo(const double* HWY_RESTRICT in0, const double* HWY_RESTRICT in1,
                            double* HWY_RESTRICT out0, double* HWY_RESTRICT out1,
                            PointStatus* HWY_RESTRICT status, std::size_t n, const F& f) {
  const Dd d;
  const std::size_t lanes = hn::Lanes(d);
  for (std::size_t begin = 0; begin < n; begin += kBlock) {
    const std::size_t end = std::min(n, begin + kBlock);
    auto bad = hn::FirstN(d, 0);
    std::size_t i = begin;
    for (; i + lanes <= end; i += lanes) {
      Vd r0, r1;
      f(hn::LoadU(d, in0 + i), hn::LoadU(d, in1 + i), r0, r1);
      hn::StoreU(r0, d, out0 + i);
      hn::StoreU(r1, d, out1 + i);
      bad = hn::Or(bad, hn::Not(hn::And(hn::IsFinite(r0), hn::IsFinite(r1))));
    }
    if (i < end) {
      const std::size_t count = end - i;
      Vd r0, r1;
      f(LoadPadded(d, in0 + i, count), LoadPadded(d, in1 + i, count), r0, r1);
      StorePartial(d, r0, out0 + i, count);
      StorePartial(d, r1, out1 + i, count);
      bad = hn::Or(bad, hn::Not(hn::And(hn::IsFinite(r0), hn::IsFinite(r1))));
    }
    if (hn::AllFalse(d, bad)) {
      std::memset(static_cast<void*>(status + begin), 0, (end - begin) * sizeof(PointStatus));
      static_assert(static_cast<int>(PointStatus::ok) == 0);
    } else {
      for (std::size_t j = begin; j < end; ++j) {
        status[j] = closedFormStatus(finite2(in0[j], in1[j]), finite2(out0[j], out1[j]));
      }
    }
  }
}

}  // namespace swath::simd::HWY_NAMESPACE
HWY_AFTER_NAMESPACE();

#endif  // per-target include guard
