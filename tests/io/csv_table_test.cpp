#include <gtest/gtest.h>
#include <swath/csv_table.h>
#include <swath/error.h>

#include <filesystem>
#include <fstream>

namespace swath {
namespace {

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::path(SWATH_TEST_TMP_DIR) / "csv";
  std::filesystem::create_directories(dir);
  return dir / name;
}

void writeText(const std::filesystem::path& p, const std::string& text) {
  std::ofstream(p) << text;
}

std::string errorOf(const std::filesystem::path& p) {
  try {
    readCsvColumns(p, {"line", "sample"}, {"height"});
  } catch (const Error& e) {
    return e.getMessage();
  }
  return "";
}

TEST(CsvTable, ReadsNamedColumnsInAnyOrderWithOptionalOnes) {
  const auto p = scratch("ok.csv");
  writeText(p, "id, Sample ,LINE,height\r\n1,10.5,20,-3\n2,11,21.25,1e3\n\n");
  const CsvColumns c = readCsvColumns(p, {"line", "sample"}, {"height", "absent"});
  ASSERT_EQ(c.rows(), 2u);
  EXPECT_EQ(*c.find("line"), (std::vector<double>{20, 21.25}));
  EXPECT_EQ(*c.find("sample"), (std::vector<double>{10.5, 11}));
  EXPECT_EQ(*c.find("height"), (std::vector<double>{-3, 1000}));
  EXPECT_EQ(c.find("absent"), nullptr);
}

TEST(CsvTable, BadInputNamesFileRowAndColumn) {
  const auto p = scratch("bad.csv");
  writeText(p, "line,sample\n1,2\n3,oops\n");
  {
    const std::string m = errorOf(p);
    EXPECT_NE(m.find("bad.csv"), std::string::npos) << m;
    EXPECT_NE(m.find("row 2, column \"sample\""), std::string::npos) << m;
  }
  writeText(p, "line,sample\n1,nan\n");
  EXPECT_NE(errorOf(p).find("finite number"), std::string::npos);
  writeText(p, "line,sample\n1\n");
  EXPECT_NE(errorOf(p).find("row 1 has no value for column \"sample\""), std::string::npos);
  writeText(p, "x,y\n1,2\n");
  EXPECT_NE(errorOf(p).find("no column \"line\""), std::string::npos);
  writeText(p, "line,sample\n");
  EXPECT_NE(errorOf(p).find("no data rows"), std::string::npos);
  writeText(p, "");
  EXPECT_NE(errorOf(p).find("empty"), std::string::npos);
  EXPECT_NE(errorOf(scratch("missing.csv")).find("cannot open"), std::string::npos);
}

TEST(CsvWriter, NothingUnderTheFinalNameUntilCommit) {
  const auto p = scratch("out.csv");
  std::filesystem::remove(p);
  {
    CsvWriter w(p, {"a", "b"});
    w.row({CsvWriter::number(0.1), CsvWriter::number(1.0 / 3.0)});
    EXPECT_FALSE(std::filesystem::exists(p));
  }
  EXPECT_FALSE(std::filesystem::exists(p));
  for (const auto& entry : std::filesystem::directory_iterator(p.parent_path())) {
    EXPECT_EQ(entry.path().filename().string().find(".out.csv."), std::string::npos)
        << "temporary file left behind: " << entry.path();
  }
  {
    CsvWriter w(p, {"a", "b"});
    w.row({CsvWriter::number(0.1), CsvWriter::number(1.0 / 3.0)});
    w.commit();
  }
  const CsvColumns c = readCsvColumns(p, {"a", "b"});
  EXPECT_EQ(c.values[0][0], 0.1);
  EXPECT_EQ(c.values[1][0], 1.0 / 3.0);
  EXPECT_THROW(CsvWriter(scratch("no/such/dir/out.csv"), {"a"}), Error);
}

}  // namespace
}  // namespace swath
