#pragma once
/// The instruction set the batch kernels run at. One binary carries every x86-64 target
/// (baseline, SSE4, AVX2, AVX-512, through Highway's dynamic dispatch) and runs the widest the
/// CPU has; `SWATH_SIMD=baseline|sse4|avx2|avx512` in the environment forces one, for tests and
/// for comparing machines. Every target gives the scalar face's values (docs/simd.md).

#include <string>
#include <string_view>
#include <vector>

namespace swath {

/// The target the batch kernels run at now: "avx512", "avx2", "sse4" or "baseline".
std::string simdTargetName();

/// The targets this CPU can run and this build carries, widest first.
std::vector<std::string> availableSimdTargets();

/// Runs the batch kernels at `name` from now on ("baseline", "sse4", "avx2", "avx512"), or at
/// the widest available for "" or "auto". Throws swath::Error (INVALID_USE) naming `name` when
/// it is unknown or this CPU cannot run it. Not to be called while batch kernels run.
void setSimdTarget(std::string_view name);

/// Applies SWATH_SIMD once per process (every batch face calls it before its first dispatch;
/// the CLI calls it first, so that a bad value is reported before any work). Throws
/// swath::Error naming SWATH_SIMD when its value is unknown or not available here.
void applySimdEnvironment();

}  // namespace swath
