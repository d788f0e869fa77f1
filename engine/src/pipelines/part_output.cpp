#include "pipelines/part_output.h"

#include <swath/error.h>

namespace swath::pipelines {

RasterSpec partSpec(const RasterSpec& whole, const PartRows& rows) {
  RasterSpec spec = whole;
  spec.height = rows.rows;
  GeoTransform g = whole.geoTransform.value_or(GeoTransform{0.0, 1.0, 0.0, 0.0, 0.0, -1.0});
  // The pixel (0, firstRow) of the whole is the part's origin.
  g.originX += rows.firstRow * g.rowRotation;
  g.originY += rows.firstRow * g.pixelHeight;
  spec.geoTransform = g;
  return spec;
}

void markPart(RasterWriter& writer, const OutputPart& part, const PartRows& rows) {
  if (part.whole()) return;
  writer.setMetadataItem(kPartKey, part.text());
  writer.setMetadataItem(kPartFirstRowKey, std::to_string(rows.firstRow));
  writer.setMetadataItem(kWholeHeightKey, std::to_string(rows.wholeRows));
}

SkipDecision decideSkip(const std::filesystem::path& out, const RasterSpec& spec,
                        bool skipExisting) {
  SkipDecision decision;
  if (!skipExisting) return decision;
  const ExistingOutput existing = inspectExistingOutput(out, spec);
  decision.description = existing.description;
  switch (existing.state) {
    case ExistingOutputState::absent:
      break;
    case ExistingOutputState::complete:
      decision.skip = true;
      break;
    case ExistingOutputState::unreadable:
      decision.warnings.push_back(out.string() + " exists but is not a readable raster (" +
                                  existing.description + "): computing it again");
      break;
    case ExistingOutputState::different:
      throw Error(Error::INVALID_USE,
                  "--skip-existing: " + out.string() + " exists but is not this output: " +
                      existing.description + "; remove it or choose another name",
                  "decideSkip");
  }
  return decision;
}

}  // namespace swath::pipelines
