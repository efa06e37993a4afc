// Tests of the locus-table reader (locus_table_file.hpp): a derived table's errors name the
// file, the JSON path and the value as written. Oracle: the hand-written table text.

#include "loci/locus_table_file.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

namespace pmloci::loci {
namespace {

std::string table_text(const std::string& exponents, const std::string& extra = "") {
  return R"({"mechanism_fingerprint": "abc123", "mechanism": {"name": "m"}, )" + extra +
         R"("case1": {"terms": [{"exponents": [2, 0, 0, 0, 0, 0, 0, 0, 0], "rational": "1/2", "value": 0.5},
                                {"exponents": )" +
         exponents + R"(, "rational": "-3", "value": -3}]}})";
}

/// Writes `text` to a temporary file, reads case 1, returns the error message ("" if none).
std::string read_error(const std::string& text, std::string* path = nullptr) {
  const std::string file = ::testing::TempDir() + "pmloci_locus_table_file_test.loci.json";
  std::ofstream(file, std::ios::binary) << text;
  std::string message;
  try {
    const LocusTableFile t = read_locus_table_file(file, ActuationCase::case1);
    EXPECT_EQ(t.mechanism_fingerprint, "abc123");
    EXPECT_EQ(t.mechanism_name, "m");
    EXPECT_EQ(t.table.terms.size(), 2u);
  } catch (const geometry::InputFileError& e) {
    message = e.what();
    if (path != nullptr) *path = e.json_path();
    EXPECT_EQ(e.file(), file);
  }
  std::remove(file.c_str());
  return message;
}

TEST(LocusTableFile, ValidTableReads) {
  EXPECT_EQ(read_error(table_text("[0, 1, 0, 1, 0, 0, 0, 0, 0]")), "");
}

TEST(LocusTableFile, OutOfRangeExponentNamesFileAndPath) {
  // Was reported as "make_dense_locus(): exponents must be in [0, 8], got (31, 0, 0)".
  std::string path;
  const std::string what = read_error(table_text("[31, 0, 0, 0, 0, 0, 0, 0, 0]"), &path);
  EXPECT_EQ(path, "/case1/terms/1/exponents/0") << what;
  EXPECT_NE(what.find("got 31"), std::string::npos) << what;
  EXPECT_NE(what.find("power of x"), std::string::npos) << what;
  EXPECT_EQ(what.find("make_dense_locus"), std::string::npos) << what;
  EXPECT_NE(read_error(table_text("[0, 0, 0, 0, 0, 0, 0, 0, 40]"), &path), "");
  EXPECT_EQ(path, "/case1/terms/1/exponents/8");
  EXPECT_NE(read_error(table_text("[0, 0, 0, 0, 0, 0, 0, 0, 1.5]"), &path), "");
  EXPECT_EQ(path, "/case1/terms/1/exponents/8");
}

TEST(LocusTableFile, StrictJson) {
  std::string path;
  const std::string dup = read_error(table_text("[0, 0, 0, 0, 0, 0, 0, 0, 0]", R"("case2": 1, "case2": 2, )"), &path);
  EXPECT_EQ(path, "/case2") << dup;
  EXPECT_NE(dup.find("duplicate key"), std::string::npos) << dup;
  std::string overflow = table_text("[0, 0, 0, 0, 0, 0, 0, 0, 0]");
  overflow.replace(overflow.find("-3}"), 2, "-1e999");
  const std::string o = read_error(overflow, &path);
  EXPECT_EQ(path, "/case1/terms/1/value") << o;
  EXPECT_NE(o.find("1e999"), std::string::npos) << o;
  const std::string no_print = read_error(R"({"case1": {"terms": []}})", &path);
  EXPECT_EQ(path, "/mechanism_fingerprint") << no_print;
}

}  // namespace
}  // namespace pmloci::loci
