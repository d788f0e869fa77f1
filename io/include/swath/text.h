#pragma once
/// Text helpers of the seed: reading a whole file, cleaning a model-state string, and parsing
/// the JSON inside it.

#include <nlohmann/json.hpp>
#include <string>

namespace swath {

/// Reads the whole file into `str` (cleared first), byte for byte. Returns false when the file
/// cannot be opened or read, or is a directory. Unlike the reference implementation, prints nothing: failure is the return value.
bool readFileInString(std::string const& filename, std::string& str);

/// Replaces control characters with '\n', in place. Departs from the reference (QUIRKS U15),
/// which also replaced tab and every byte of UTF-8: here tab and bytes >= 0x80 are kept, so a
/// UTF-8 string survives; DEL (0x7f) and the other C0 controls become newlines.
void sanitize(std::string& input);

/// sanitize(), then parses from the first '{' to the last '}' inclusive (from the start when
/// there is no '{'). Throws nlohmann::json::parse_error when that text is not JSON.
nlohmann::json stateAsJson(std::string modelState);

}  // namespace swath
