#pragma once
// What both fuzzers demand of every swath::Error: a message of one line, not empty, with no
// control character (a user reads it after "swath: error: ").

#include <swath/error.h>

#include <cstdio>
#include <cstdlib>
#include <string>

namespace swath::fuzz {

/// Fails loudly (an abort libFuzzer reports, with the input) when `e` is not one printable line.
inline void checkOneLine(const swath::Error& e) {
  const std::string& m = e.getMessage();
  bool printable = !m.empty();
  for (const char c : m) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x20 || byte == 0x7f) printable = false;
  }
  if (!printable) {
    std::fprintf(stderr, "swath::Error that is not one printable line: [%s]\n", m.c_str());
    std::abort();
  }
}

}  // namespace swath::fuzz
