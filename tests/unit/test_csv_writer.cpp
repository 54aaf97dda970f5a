// CsvWriter on hand-written records: RFC 4180 quoting (expected fields written out by the RFC's
// rules), the columns of a null matrix, and the error for a column the header lacks.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "csv_writer.hpp"

// One namespace per file: the test files are compiled in batches (tests/CMakeLists.txt).
namespace unity_test_csv_writer {

namespace {
using moro::cli::append_csv_field;
using moro::cli::CsvWriter;

std::string field(const std::string& s) {
  std::string out;
  append_csv_field(out, s);
  return out;
}

TEST(CsvWriter, QuotesOnlyWhatNeedsIt) {
  EXPECT_EQ(field("1.5e-07"), "1.5e-07");
  EXPECT_EQ(field("a,b"), "\"a,b\"");
  EXPECT_EQ(field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(field(""), "");
}

TEST(CsvWriter, StringsAreUnescapedThenQuoted) {
  CsvWriter w;
  std::string out = "kept\n";
  out += "{\"q\":[1,-2.5e-300],\"name\":\"a,\\\"b\\\"\\n\",\"ok\":true}\n";
  w.convert(out, 5, 1);
  EXPECT_EQ(out, "kept\nq1,q2,name,ok,outside_limits\n1,-2.5e-300,\"a,\"\"b\"\"\n\",true,\n");
}

TEST(CsvWriter, NullMatrixKeepsItsColumnsAndANewColumnIsAnError) {
  CsvWriter w;
  std::string out = "{\"q\":[0,1],\"J\":null}\n";
  w.convert(out, 0, 1);
  // 2 joints, 6 rows vx..wz (no "task" in the record): 12 empty J fields.
  const std::string header = out.substr(0, out.find('\n'));
  EXPECT_EQ(header.rfind("q1,q2,J_vx_q1,J_vx_q2,J_vy_q1,", 0), 0u) << header;
  EXPECT_NE(header.find(",J_wz_q2,outside_limits"), std::string::npos) << header;
  EXPECT_EQ(out.substr(out.find('\n') + 1), "0,1" + std::string(13, ',') + "\n");
  const size_t before = out.size();
  out += "{\"q\":[0,1],\"extra\":3}\n";
  try {
    w.convert(out, before, 3);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("stdin:3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'extra'"), std::string::npos) << e.what();
  }
}

}  // namespace

}  // namespace unity_test_csv_writer
