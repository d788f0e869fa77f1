// The two ways io/ makes foreign text fit for a one-line error: folding (GDAL's messages, CRS
// names) and escaping (an ISD's keys and bytes).

#include <gtest/gtest.h>

#include <swath/error_text.h>

namespace swath {
namespace {

TEST(ErrorText, OneLineFoldsEveryRunOfControlsAndBlanksToOneSpace) {
  EXPECT_EQ(oneLine("  GCS\n\r\t Mars 2000\x7f\x01 (sphere)  "), "GCS Mars 2000 (sphere)");
  EXPECT_EQ(oneLine("\n\n"), "");
  EXPECT_EQ(oneLine("plain"), "plain");
  EXPECT_EQ(oneLine("caf\xc3\xa9"), "caf\xc3\xa9");  // UTF-8 is kept
}

TEST(ErrorText, EscapedControlsWritesJsonEscapesAndKeepsTheRest) {
  EXPECT_EQ(escapedControls("a\nb\tc\rd"), "a\\nb\\tc\\rd");
  EXPECT_EQ(escapedControls(std::string("\x01\x7f\x1f", 3)), "\\u0001\\u007f\\u001f");
  EXPECT_EQ(escapedControls(std::string("nul\0end", 7)), "nul\\u0000end");
  EXPECT_EQ(escapedControls("  spaces stay  "), "  spaces stay  ");
  EXPECT_EQ(escapedControls("caf\xc3\xa9"), "caf\xc3\xa9");
}

}  // namespace
}  // namespace swath
