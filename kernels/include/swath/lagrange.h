#pragma once
/// Lagrange interpolation of equally spaced samples: the per-point formula behind the seed's
/// lagrangeInterp, shared with the batch face (an ephemeris, vectorLength 3, at many times).
///
/// Samples v_i (each a vector of vectorLength values, stored time-major: v_i[j] at
/// valueArray[i * vectorLength + j]) are taken at t_i = startTime + i * delTime. A time t falls
/// at fractional index f = (t - startTime) / delTime; the interval used is
/// k = clamp(trunc(f), 0, numTime - 2) and tau = f - k (tau is outside [0, 1] only outside the
/// data, where the same polynomial is extrapolated, as the reference does).
///
/// The order n (the number of samples used, degree n - 1) is the largest of 8, 6, 4, 2 for which
/// the n samples k - n/2 + 1 ... k + n/2 all exist (the reference's rule: 8 needs k >= 3 and
/// k < numTime - 4, ...), then lowered to the caller's limit. With nodes m_j = j - n/2 + 1 the
/// weights are the Lagrange basis polynomials evaluated at tau:
///   w_j(tau) = prod_{i != j} (tau - m_i) / (m_j - m_i),
/// and the result is sum_j w_j * v_{k - n/2 + 1 + j}. The denominators are exact integers
/// (-1)^(n-1-j) j! (n-1-j)!. Every index read lies in [0, numTime - 1] whatever the time.

#include <algorithm>
#include <cmath>

namespace swath {

/// The highest order the reference (and swath) interpolates with.
inline constexpr int kLagrangeMaxOrder = 8;

/// 1 / prod_{i != j} (j - i) = 1 / ((-1)^(n-1-j) j! (n-1-j)!) for n = 2, 4, 6, 8 (row n/2 - 1):
/// the weights multiply by these rather than divide per point (each is the correctly rounded
/// reciprocal of an exact integer, so a weight moves by at most an ulp from the quotient).
inline constexpr double kLagrangeInverseDenominators[4][kLagrangeMaxOrder] = {
    {-1.0, 1.0},
    {-1.0 / 6, 1.0 / 2, -1.0 / 2, 1.0 / 6},
    {-1.0 / 120, 1.0 / 24, -1.0 / 12, 1.0 / 12, -1.0 / 24, 1.0 / 120},
    {-1.0 / 5040, 1.0 / 720, -1.0 / 240, 1.0 / 144, -1.0 / 144, 1.0 / 240, -1.0 / 720,
     1.0 / 5040},
};

/// Which samples to combine, and with which weights, for one time.
struct LagrangeStencil {
  int first = 0;  ///< index of the first sample used
  int order = 2;  ///< number of samples used: 2, 4, 6 or 8
  double weight[kLagrangeMaxOrder] = {};
};

/// The order limit swath uses for a requested i_order >= 2 (QUIRKS U6): an odd order is lowered
/// to the even order below it, and nothing above 8 is used. Callers check i_order >= 2 first.
constexpr int lagrangeOrderLimit(int requestedOrder) noexcept {
  const int even = requestedOrder - requestedOrder % 2;
  return even > kLagrangeMaxOrder ? kLagrangeMaxOrder : even;
}

/// The order used on interval `index` (0 <= index <= numTime - 2): the largest of 8, 6, 4, 2
/// whose samples index - n/2 + 1 ... index + n/2 all exist, then lowered to orderLimit.
constexpr int lagrangeOrderAt(int numTime, int index, int orderLimit) noexcept {
  int order = 2;
  if (index >= 3 && index < numTime - 4) {
    order = 8;
  } else if (index >= 2 && index < numTime - 3) {
    order = 6;
  } else if (index >= 1 && index < numTime - 2) {
    order = 4;
  }
  return order < orderLimit ? order : orderLimit;
}

/// The stencil for `time`, for numTime >= 2 samples, delTime != 0 and orderLimit one of 2, 4, 6,
/// 8 (from lagrangeOrderLimit). A NaN time gives NaN weights.
inline LagrangeStencil lagrangeStencil(int numTime, double startTime, double delTime, double time,
                                       int orderLimit) noexcept {
  const double fractionalIndex = (time - startTime) / delTime;
  // Clamp while still a double so that huge, infinite and NaN times convert without overflow
  // (a NaN fails both comparisons and lands on 0; its tau stays NaN).
  const double lastInterval = static_cast<double>(numTime - 2);
  double clamped = std::trunc(fractionalIndex);
  clamped = clamped < lastInterval ? clamped : lastInterval;
  clamped = clamped > 0.0 ? clamped : 0.0;
  const int index = static_cast<int>(clamped);
  const double tau = fractionalIndex - clamped;

  const int order = lagrangeOrderAt(numTime, index, orderLimit);

  LagrangeStencil s;
  s.order = order;
  s.first = index - order / 2 + 1;
  // Products of (tau - m_i) over the nodes before and after j, so that each weight costs O(1).
  double before[kLagrangeMaxOrder];
  double after[kLagrangeMaxOrder];
  const int firstNode = 1 - order / 2;
  before[0] = 1.0;
  for (int j = 1; j < order; ++j) before[j] = before[j - 1] * (tau - (firstNode + j - 1));
  after[order - 1] = 1.0;
  for (int j = order - 2; j >= 0; --j) after[j] = after[j + 1] * (tau - (firstNode + j + 1));
  const double* inverse = kLagrangeInverseDenominators[order / 2 - 1];
  for (int j = 0; j < order; ++j) s.weight[j] = before[j] * after[j] * inverse[j];
  return s;
}

/// out[c] = sum_j weight[j] * valueArray[(first + j) * vectorLength + c], for c < vectorLength,
/// summed in increasing j (the reference's order).
inline void lagrangeCombine(const LagrangeStencil& s, const double* valueArray, int vectorLength,
                            double* out) noexcept {
  for (int c = 0; c < vectorLength; ++c) out[c] = 0.0;
  for (int j = 0; j < s.order; ++j) {
    const double* sample = valueArray + static_cast<long>(s.first + j) * vectorLength;
    for (int c = 0; c < vectorLength; ++c) out[c] += s.weight[j] * sample[c];
  }
}

/// One interpolated vector: the stencil for `time`, then the weighted sum. Preconditions as
/// lagrangeStencil; valueArray holds numTime * vectorLength values, out vectorLength.
inline void lagrangeInterpPoint(int numTime, const double* valueArray, double startTime,
                                double delTime, double time, int vectorLength, int orderLimit,
                                double* out) noexcept {
  const LagrangeStencil s = lagrangeStencil(numTime, startTime, delTime, time, orderLimit);
  lagrangeCombine(s, valueArray, vectorLength, out);
}

}  // namespace swath
