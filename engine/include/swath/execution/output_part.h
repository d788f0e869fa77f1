#pragma once
/// One part of a raster job's output grid (`--tile I/N`): part I of N takes whole rows of the
/// pipeline's tiles (its output blocks: 256 rows by default), as evenly as they divide, so that
/// the part computes exactly the tiles the whole run computes there, value for value. Part I
/// of N, over T rows of tiles, is tile rows [floor(I T / N), floor((I + 1) T / N)): the parts
/// differ by at most one tile row, the larger ones last. N above T is an error: some part would
/// be empty, and an empty GeoTIFF cannot exist.

#include <string>
#include <string_view>

namespace swath {

struct OutputPart {
  int index = 0;  ///< I, 0 <= I < count
  int count = 1;  ///< N; 1 is the whole grid

  bool whole() const { return count == 1; }
  /// "I/N", as --tile takes it.
  std::string text() const;
};

/// Parses "I/N" (decimal integers, 0 <= I < N). Throws swath::Error (INVALID_USE) with a line
/// that names `option` and says what is wrong ("--tile 8/8: I must be below N").
OutputPart parseOutputPart(std::string_view text, std::string_view option = "--tile");

/// The rows of the whole grid a part covers: [firstRow, firstRow + rows).
struct PartRows {
  int firstRow = 0;
  int rows = 0;
  int wholeRows = 0;  ///< the whole grid's height
};

/// The rows of `part` of a grid `height` rows tall cut into tiles `tileRows` rows tall (the
/// last one may be short). Throws swath::Error (INVALID_USE) naming --tile when the grid has
/// fewer rows of tiles than parts.
PartRows partRows(const OutputPart& part, int height, int tileRows);

}  // namespace swath
