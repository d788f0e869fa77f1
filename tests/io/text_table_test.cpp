#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <swath/error.h>
#include <swath/text_table.h>

#include <filesystem>
#include <fstream>

namespace swath {
namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const std::filesystem::path dir = std::filesystem::path(SWATH_TEST_TMP_DIR) / "text_table";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

TEST(TextTable, ReadsQuotedFieldsCommentsAndLineNumbers) {
  const TextTable t = readTextTable(write(
      "jobs.csv",
      "# a mission\n\nCommand , ISD,out\r\n"
      "dem2image, a.json ,\"x, y.tif\"\n"
      "# skipped\n"
      "ortho,\"say \"\"hi\"\"\",\"two\nlines\"\n"
      "ortho-grid,b.json\n"));
  EXPECT_EQ(t.header, (std::vector<std::string>{"command", "isd", "out"}));
  EXPECT_EQ(t.headerLine, 3);
  ASSERT_EQ(t.rows.size(), 3u);
  EXPECT_EQ(t.rows[0].line, 4);
  EXPECT_EQ(t.rows[0].fields, (std::vector<std::string>{"dem2image", "a.json", "x, y.tif"}));
  EXPECT_EQ(t.rows[1].line, 6);
  EXPECT_EQ(t.rows[1].fields[1], "say \"hi\"");
  EXPECT_EQ(t.rows[1].fields[2], "two\nlines");
  EXPECT_EQ(t.rows[2].line, 8);
  EXPECT_EQ(t.rows[2].fields, (std::vector<std::string>{"ortho-grid", "b.json", ""}));
}

TEST(TextTable, NamesTheFileAndLineOfWhatItCannotRead) {
  using testing::HasSubstr;
  const auto messageOf = [](const std::filesystem::path& p) {
    try {
      readTextTable(p);
    } catch (const Error& e) {
      return e.getMessage();
    }
    return std::string();
  };
  EXPECT_THAT(messageOf(write("wide.csv", "a,b\n1,2\n1,2,3\n")), HasSubstr("wide.csv: line 3 has 3 fields, the header 2"));
  EXPECT_THAT(messageOf(write("open.csv", "a,b\n1,\"2\n")), HasSubstr("open.csv: line 2: a quote is not closed"));
  EXPECT_THAT(messageOf(write("empty.csv", "# nothing\n")), HasSubstr("no header row"));
  EXPECT_THAT(messageOf("/no/such/jobs.csv"), HasSubstr("/no/such/jobs.csv: cannot open the file"));
}

}  // namespace
}  // namespace swath
