#pragma once
/// The inputs of the distortion throughput measurements, in one place for `swath bench`
/// (workloads_distortion.cpp) and the Google Benchmark program (bench/distortion_bench.cpp):
/// per model, the coefficient set and point range of ../shared/reference/throughput.md, and the
/// reference implementation's own ns/point from that table, to compare against.

#include <swath/distortion.h>

#include <span>
#include <string_view>
#include <vector>

namespace swath {

struct DistortionBenchSet {
  DistortionType type;
  std::string_view name;    ///< the enumerator's name ("RADIAL"), as in workload names
  std::string_view source;  ///< where the coefficients come from
  std::vector<double> coefficients;
  double focalLengthMm;
  double halfRangeMm;  ///< points uniform in [-halfRangeMm, halfRangeMm]^2
  double referenceRemoveNs;  ///< throughput.md, ns/point of removeDistortion
  double referenceApplyNs;   ///< throughput.md, ns/point of applyDistortion
};

/// One set per model, indexed by DistortionType (the model list's order).
std::span<const DistortionBenchSet> distortionBenchSets();

/// The set of `type`.
const DistortionBenchSet& distortionBenchSet(DistortionType type);

/// `count` points uniform in the set's square (a fixed seed: every run sees the same points).
void distortionBenchPoints(const DistortionBenchSet& set, std::size_t count,
                           std::vector<double>& x, std::vector<double>& y);

}  // namespace swath
