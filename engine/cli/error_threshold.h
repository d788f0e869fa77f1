#pragma once
// --error-threshold PX, the bounded-error mode of dem2image, ortho and ortho-grid (gdalwarp's -et), and the
// words their summary lines use for the mode that ran.

#include <CLI/CLI.hpp>

#include <cstddef>
#include <string>

namespace swath::cli {

/// Adds --error-threshold to `cmd`, into `thresholdPx` (0, the default: exact).
void addErrorThresholdOption(CLI::App* cmd, double& thresholdPx);

/// "exact", or "approximate (--error-threshold 0.01 px: N pixels interpolated, largest error
/// checked E px)".
std::string errorModeText(double thresholdPx, std::size_t interpolated, double largestCheckedPx);

}  // namespace swath::cli
