// Tests of the strict JSON reading layer (geometry/json_reader.hpp) shared by every file format,
// and of the mechanism loader's checks after unit conversion (issue: values that pass the file
// check but are no longer valid in metres). The oracle is the JSON text itself: the path of the
// offending value and the value as written are known from the input.

#include "geometry/json_reader.hpp"

#include <sys/stat.h>

#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "geometry/mechanism_io.hpp"

#ifndef PMLOCI_DATA_DIR
#error "PMLOCI_DATA_DIR must name the data directory"
#endif

namespace pmloci::geometry {
namespace {

JsonLimits test_limits() {
  JsonLimits l;
  l.max_bytes = 4096;
  l.max_depth = 8;
  l.format = "test/1";
  l.needed_depth = 2;
  return l;
}

/// The InputFileError of parsing `text`, or a failure.
InputFileError error_of(const std::string& text) {
  try {
    parse_json_strict(text, "in.json", test_limits());
  } catch (const InputFileError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for " << text;
  return InputFileError("", "", "");
}

TEST(JsonReader, DuplicateKeyNamesItsPath) {
  const InputFileError e = error_of(R"({"a": {"b": [1, {"c": 1, "c": 2}]}})");
  EXPECT_EQ(e.file(), "in.json");
  EXPECT_EQ(e.json_path(), "/a/b/1/c");
  EXPECT_NE(std::string(e.what()).find("duplicate key \"c\""), std::string::npos) << e.what();
}

TEST(JsonReader, NumberOverflowNamesPathAndText) {
  const InputFileError e = error_of(R"({"a": [0, 1e400]})");
  EXPECT_EQ(e.json_path(), "/a/1");
  EXPECT_NE(std::string(e.what()).find("1e400"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("in.json"), std::string::npos) << e.what();
  EXPECT_EQ(std::string(e.what()).find("json.exception"), std::string::npos) << e.what();
}

TEST(JsonReader, NestingAndSizeLimits) {
  // 9 levels > 8: stopped while parsing, before the document exists.
  const InputFileError deep = error_of("{\"a\": [[[[[[[[1]]]]]]]]}");
  EXPECT_NE(std::string(deep.what()).find("nested more than 8 levels"), std::string::npos)
      << deep.what();
  EXPECT_NE(std::string(deep.what()).find("a test/1 file needs 2"), std::string::npos);
  // 200 000 levels (the crash of a recursive copy): an error, not a stack overflow.
  JsonLimits big = test_limits();
  big.max_bytes = 1 << 20;
  EXPECT_THROW(parse_json_strict(std::string(200000, '[') + std::string(200000, ']'), "deep.json",
                                 big),
               InputFileError);
  const InputFileError large = error_of("[" + std::string(5000, ' ') + "]");
  EXPECT_NE(std::string(large.what()).find("larger than the limit of 4096 bytes"),
            std::string::npos)
      << large.what();
  EXPECT_NE(std::string(error_of("  ").what()).find("is empty"), std::string::npos);
  EXPECT_NE(std::string(error_of("{\"a\": tru}").what()).find("is not valid JSON"),
            std::string::npos);
}

TEST(JsonReader, FileChecks) {
  try {
    read_json_file("/nonexistent/x.json", test_limits());
    ADD_FAILURE();
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/x.json: no such file"), std::string::npos)
        << e.what();
  }
  try {
    read_json_file("/", test_limits());
    ADD_FAILURE();
  } catch (const InputFileError& e) {
    EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
  }
  const std::string fifo = ::testing::TempDir() + "pmloci_json_reader_fifo";
  std::remove(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A FIFO is refused before it is opened (opening it would block without a writer).
  EXPECT_THROW(read_json_file(fifo, test_limits()), InputFileError);
  std::remove(fifo.c_str());
}

TEST(JsonReader, ValidTextParses) {
  const nlohmann::json j = parse_json_strict(R"({"a": [1, 2.5, "x"], "b": {"c": null}})", "ok",
                                             test_limits());
  EXPECT_EQ(j["a"][1].get<double>(), 2.5);
  EXPECT_EQ(describe_json(j["a"][1]), "2.5");
}

// ---- The mechanism loader after unit conversion ------------------------------------------------

std::string prototype_text() {
  std::ifstream in(std::string(PMLOCI_DATA_DIR) + "/mechanisms/prototype_table_3_1.json");
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The message of parsing the prototype with `key`'s first value replaced by `value`.
std::string mechanism_error(const std::string& key, const std::string& value,
                            std::string* path = nullptr) {
  std::string text = prototype_text();
  const std::string needle = "\"" + key + "\":";
  const auto at = text.find(needle);
  EXPECT_NE(at, std::string::npos) << key;
  auto begin = at + needle.size();
  while (text[begin] == ' ') ++begin;
  const auto end = text.find_first_of(",}\n", begin);
  text.replace(begin, end - begin, value);
  try {
    parse_mechanism(text, "five.json");
  } catch (const MechanismFileError& e) {
    if (path != nullptr) *path = e.json_path();
    return e.what();
  }
  ADD_FAILURE() << "accepted " << key << " = " << value;
  return "";
}

TEST(JsonReader, MechanismValueThatVanishesInMetres) {
  // 5e-324 mm is > 0 in the file and 0 in metres: reported with file, path, value as written.
  std::string path;
  const std::string what = mechanism_error("l2", "5e-324", &path);
  EXPECT_EQ(path.substr(path.size() - 3), "/l2") << what;
  EXPECT_NE(what.find("five.json"), std::string::npos) << what;
  EXPECT_NE(what.find("5e-324"), std::string::npos) << what;
  EXPECT_EQ(what.find("validate()"), std::string::npos) << what;
  EXPECT_EQ(what.find("legs["), std::string::npos) << what;
  const std::string d = mechanism_error("link_diameter", "2e-323", &path);
  EXPECT_EQ(path, "/link_diameter") << d;
  EXPECT_NE(d.find("2e-323"), std::string::npos) << d;
}

TEST(JsonReader, MechanismNumberOverflowAndDuplicate) {
  std::string path;
  const std::string what = mechanism_error("l2", "1e400", &path);
  EXPECT_EQ(path.substr(path.size() - 3), "/l2") << what;
  EXPECT_NE(what.find("1e400"), std::string::npos) << what;
  const std::string dup = mechanism_error("link_diameter", "10, \"link_diameter\": 11", &path);
  EXPECT_EQ(path, "/link_diameter") << dup;
  EXPECT_NE(dup.find("duplicate key"), std::string::npos) << dup;
}

}  // namespace
}  // namespace pmloci::geometry
