#include "error_threshold.h"

#include "number_checks.h"

#include <cstdio>

namespace swath::cli {

void addErrorThresholdOption(CLI::App* cmd, double& thresholdPx) {
  cmd->add_option("--error-threshold", thresholdPx,
                  "Bounded-error mode, as gdalwarp's -et: image pixels the results may be off "
                  "by, interpolated on a lattice whose every cell is checked against exact "
                  "solutions inside it (else solved finer or exactly); default 0: every pixel "
                  "exact")
      ->check(nonNegativeNumber());
}

std::string errorModeText(double thresholdPx, std::size_t interpolated, double largestCheckedPx) {
  if (!(thresholdPx > 0.0)) return "exact";
  char text[200];
  std::snprintf(text, sizeof text,
                "approximate (--error-threshold %g px: %zu pixels interpolated, largest error "
                "checked %.2g px)",
                thresholdPx, interpolated, largestCheckedPx);
  return text;
}

}  // namespace swath::cli
