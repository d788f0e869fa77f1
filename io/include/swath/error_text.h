#pragma once
// Text from files and libraries made fit for swath's one-line error messages (a user reads
// them after "swath: error: "; scripts read them a line at a time).

#include <string>
#include <string_view>

namespace swath {

/// `text` from a file or from GDAL with every run of control characters and blanks (a CRS name
/// from a corrupt GeoTIFF key, a multi-line WKT, GDAL's own wrapped messages) folded to one
/// space, and the ends trimmed.
std::string oneLine(std::string_view text);

/// `text` with its control characters (C0 and DEL) written as JSON escapes, everything else
/// kept: for an ISD's keys and the parser's excerpts of its bytes, where what the file holds
/// must stay legible.
std::string escapedControls(std::string_view text);

}  // namespace swath
