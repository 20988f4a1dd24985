#include "common/config.h"

#include <gtest/gtest.h>

#include "common/testing/error_of.h"

namespace nxtmap {
namespace {

using test_support::ErrorOf;

TEST(ConfigTest, ReadsValuesAndFallsBack) {
  const ConfigReader r(ParseYamlText("mapping:\n  particles: 50\n  cell_m: 0.02\n", "t.yaml"), "",
                       "t.yaml");
  const ConfigReader m = r.Section("mapping");
  EXPECT_EQ(m.Get<int>("particles", 100), 50);
  EXPECT_DOUBLE_EQ(m.Get<double>("cell_m", 0.05), 0.02);
  EXPECT_EQ(m.Get<int>("absent", 7), 7);
  EXPECT_EQ(r.Section("nothing").Get<int>("x", 3), 3);
}

TEST(ConfigTest, BadTypeNamesKeyPathTypeAndLine) {
  const ConfigReader r(ParseYamlText("mapping:\n  particles: lots\n", "t.yaml"), "", "t.yaml");
  const std::string e = ErrorOf([&] { (void)r.Section("mapping").Get<int>("particles", 1); });
  EXPECT_NE(e.find("t.yaml"), std::string::npos) << e;
  EXPECT_NE(e.find("mapping.particles"), std::string::npos) << e;
  EXPECT_NE(e.find("an integer"), std::string::npos) << e;
  EXPECT_NE(e.find("'lots'"), std::string::npos) << e;
  EXPECT_NE(e.find("line 2"), std::string::npos) << e;
}

TEST(ConfigTest, ValidatorRejectsOutOfRange) {
  const ConfigReader r(ParseYamlText("particles: -3\n", "t"), "", "t");
  const std::string e = ErrorOf([&] { (void)r.Get<int>("particles", 1, Positive<int>()); });
  EXPECT_NE(e.find("particles: must be > 0"), std::string::npos) << e;
}

TEST(ConfigTest, UnknownKeyIsRefused) {
  const ConfigReader r(ParseYamlText("partcles: 3\n", "t"), "", "t");
  const std::string e = ErrorOf([&] { r.RejectUnknownKeys({"particles"}); });
  EXPECT_NE(e.find("partcles: unknown key"), std::string::npos) << e;
}

TEST(ConfigTest, SyntaxErrorNamesLine) {
  const std::string e = ErrorOf([] { (void)ParseYamlText("a: [1, 2\nb: 3\n", "bad.yaml"); });
  EXPECT_NE(e.find("bad.yaml: line"), std::string::npos) << e;
}

TEST(ConfigTest, ADuplicateKeyIsRefusedNamingItAndBothLines) {
  const std::string e = ErrorOf([] {
    (void)ParseYamlText("mapping:\n  maps: 10\n  grid: {cell_m: 0.05}\n  maps: 50\n", "dup.yaml");
  });
  EXPECT_EQ(e, "dup.yaml: line 4: duplicate key 'mapping.maps' (first at line 2)");
  // Deep in lists and flow mappings too.
  const std::string deep = ErrorOf([] {
    (void)ParseYamlText("obstacles:\n  - {box: [0, 0, 1, 1], box: [1, 1, 2, 2]}\n", "w.yaml");
  });
  EXPECT_NE(deep.find("duplicate key 'obstacles[0].box'"), std::string::npos) << deep;
  // The same key in different mappings is no duplicate.
  EXPECT_NO_THROW((void)ParseYamlText("a: {x: 1}\nb: {x: 2}\n", "ok.yaml"));
}

TEST(ConfigTest, NumberListChecksLength) {
  const ConfigReader r(ParseYamlText("start: [1, 2]\nok: [1, 2, 3]\n", "t"), "", "t");
  EXPECT_EQ(r.GetNumbers("ok", 3)->at(2), 3.0);
  EXPECT_FALSE(r.GetNumbers("absent", 3).has_value());
  const std::string e = ErrorOf([&] { (void)r.GetNumbers("start", 3); });
  EXPECT_NE(e.find("start: expected a list of 3 numbers"), std::string::npos) << e;
}

TEST(ConfigTest, MissingFileIsAnError) {
  EXPECT_NE(ErrorOf([] { (void)LoadYamlFile("/nonexistent/x.yaml"); }).find("cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace nxtmap
