#pragma once
/// The loop every two-in, two-out closed-form batch kernel shares (pixel <-> focal plane, the
/// geotransform both ways): sizes checked once, then a plain loop over contiguous arrays that
/// g++ vectorises, with a status from the finiteness of inputs and outputs (batch_status.h).

#include <swath/batch_status.h>
#include <swath/batch_summary.h>
#include <swath/soa_views.h>

#include <span>

namespace swath {

/// out = f(in) for each point; `f(a, b, out0, out1)` is the per-point formula the scalar face
/// also calls, inlined here.
template <class In, class Out, class PerPoint>
inline BatchSummary closedFormBatch(const char* function, In in, Out out,
                                    std::span<PointStatus> status, PerPoint&& f) {
  const std::size_t n = status.size();
  checkBatchSizes(function, n, in, out);
  const auto [in0, in1] = in.arrays();
  const auto [out0, out1] = out.arrays();
  PointStatus* st = status.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double a = in0[i], b = in1[i];
    double r0, r1;
    f(a, b, r0, r1);
    out0[i] = r0;
    out1[i] = r1;
    st[i] = closedFormStatus(finite2(a, b), finite2(r0, r1));
  }
  return BatchSummary::of(status);
}

}  // namespace swath
