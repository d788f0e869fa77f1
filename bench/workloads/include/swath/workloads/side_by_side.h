#pragma once
/// swath's throughput beside the reference implementation's, measured in the same minutes on
/// the same machine: `swath bench --reference REF.json`, REF.json written just before by
/// ../shared/reference/bench/run (schema of the reference's throughput.json: results[] with
/// kernel, detail, median_points_per_s; loadavg_start, loadavg_end).

#include <swath/workloads/throughput.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

namespace swath {

/// The prefix of the line scanner's groundToImage kernels run at the reference's
/// desiredPrecision (0.001 px) instead of swath's 1e-10 px ("ground_to_image_0.001px/ctx_isd"):
/// they stand beside the reference's groundToImage row of that ISD, the same work.
inline constexpr const char* kReferenceToleranceKernel = "ground_to_image_0.001px/";

/// The reference's points per second for swath kernel `kernel` ("remove_distortion/RADIAL",
/// "ground_to_image/ctx_isd", "ground_to_image_0.001px/ctx_isd"), when `reference` timed it.
std::optional<double> referencePointsPerS(const nlohmann::json& reference,
                                          const std::string& kernel);

/// The side-by-side table: per kernel the reference, swath scalar, batch (one thread) and
/// threaded figures in Mpts/s and the ratio batch / reference; above it the date (UTC), this
/// machine's CPU model and load average, the SIMD target and the reference run's load averages.
std::string sideBySideMarkdown(const ThroughputReport& report, const nlohmann::json& reference);

}  // namespace swath
