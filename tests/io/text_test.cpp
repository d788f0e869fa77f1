// sanitize, stateAsJson and readFileInString against the reference's cases
// (../shared/reference/utilities.json), where QUIRKS U15 departs from it tested as swath's own
// behaviour, plus cases the test makes.

#include <swath/text.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "reference.h"

namespace swath {
namespace {

using nlohmann::json;

std::string fromBytes(const json& bytes) {
  std::string out;
  for (const auto& b : bytes) out.push_back(static_cast<char>(b.get<int>()));
  return out;
}

TEST(Sanitize, ReferenceCasesWithUtf8AndTabKept) {
  SWATH_REQUIRE_SHARED();
  const json& cases = test::reference("utilities.json").at("functions").at("sanitize").at("cases");
  ASSERT_FALSE(cases.empty());
  int departures = 0;
  for (const json& c : cases) {
    SCOPED_TRACE("case " + c.at("id").dump());
    const std::string input = fromBytes(c.at("inputs").at("bytes"));
    std::string expected = fromBytes(c.at("outputs").at("bytes"));
    // QUIRKS U15: the reference also turned tab and every byte of UTF-8 into '\n'.
    for (std::size_t i = 0; i < input.size(); ++i) {
      const auto byte = static_cast<unsigned char>(input[i]);
      if (byte == '\t' || byte >= 0x80) {
        departures += expected[i] != input[i];
        expected[i] = input[i];
      }
    }
    std::string actual = input;
    sanitize(actual);
    EXPECT_EQ(actual, expected);
  }
  EXPECT_GT(departures, 0);
}

TEST(Sanitize, ControlCharactersAndDelBecomeNewlines) {
  for (int byte = 0; byte < 256; ++byte) {
    std::string s(1, static_cast<char>(byte));
    sanitize(s);
    const bool control = (byte < 0x20 && byte != '\t') || byte == 0x7f;
    EXPECT_EQ(s, control ? std::string("\n") : std::string(1, static_cast<char>(byte))) << byte;
  }
  std::string utf8 = "caf\xc3\xa9 \xe2\x9c\x93\tok\r\n";
  sanitize(utf8);
  EXPECT_EQ(utf8, "caf\xc3\xa9 \xe2\x9c\x93\tok\n\n");
}

TEST(StateAsJson, ReferenceCases) {
  SWATH_REQUIRE_SHARED();
  const json& cases =
      test::reference("utilities.json").at("functions").at("stateAsJson").at("cases");
  ASSERT_FALSE(cases.empty());
  for (const json& c : cases) {
    SCOPED_TRACE("case " + c.at("id").dump());
    const std::string state = c.at("inputs").at("modelState").get<std::string>();
    if (c.contains("outputs")) {
      EXPECT_EQ(stateAsJson(state).dump(), c.at("outputs").at("json").get<std::string>());
      continue;
    }
    // Every reference failure is a failure here too, with the same nlohmann error id (a tab in
    // a string, case 4, stays a tab under U15 and is still an unescaped control character).
    try {
      stateAsJson(state);
      ADD_FAILURE() << "parsed";
    } catch (const json::exception& e) {
      EXPECT_EQ(e.id, c.at("error").at("id").get<int>()) << e.what();
    }
  }
}

TEST(StateAsJson, Utf8StringsParse) {
  // QUIRKS U15: the reference's sanitize broke UTF-8, so this failed there.
  const json parsed = stateAsJson("MODEL\n{\"m_sensorName\": \"caf\xc3\xa9\"}\n");
  EXPECT_EQ(parsed.at("m_sensorName").get<std::string>(), "caf\xc3\xa9");
}

TEST(ReadFileInString, ReadsEveryByteAndReportsFailureSilently) {
  const std::filesystem::path dir = SWATH_TEST_TMP_DIR;
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "read_file_in_string.bin";
  const std::string contents("line one\n\0binary\xff\r\nend", 22);
  {
    std::ofstream out(file, std::ios::binary);
    out << contents;
  }
  std::string str = "stale";
  testing::internal::CaptureStdout();
  EXPECT_TRUE(readFileInString(file.string(), str));
  EXPECT_EQ(str, contents);

  const std::filesystem::path empty = dir / "empty.txt";
  std::ofstream(empty).close();
  EXPECT_TRUE(readFileInString(empty.string(), str));
  EXPECT_TRUE(str.empty());

  str = "stale";
  EXPECT_FALSE(readFileInString((dir / "does_not_exist.txt").string(), str));
  EXPECT_TRUE(str.empty());
  EXPECT_FALSE(readFileInString(dir.string(), str));
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
}

}  // namespace
}  // namespace swath
