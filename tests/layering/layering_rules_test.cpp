// The pieces of the layering check: reading the tables (and refusing broken ones), mapping
// paths to rooms and headers to families, and scanning include lines.

#include "tests/layering/layering_rules.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "common/testing/temp_files.h"
#include "tests/layering/include_scan.h"
#include "tests/layering/layering_check.h"
#include "tests/layering/rules_match.h"

namespace nxtmap::layering {
namespace {

using ::testing::ElementsAre;
using ::testing::HasSubstr;

Rules RealRules() {
  const std::string doc =
      test_support::ReadFile(std::string(NXTMAP_SOURCE_DIR) + "/docs/layering.md");
  auto rules = ParseRules(doc);
  EXPECT_TRUE(rules.ok()) << rules.error().ToString();
  return rules.ok() ? *rules : Rules{};
}

// A well-formed table, small enough that each malformed variant differs in one place.
std::string SmallDoc() {
  return "intro\n"
         "<!-- layering-table:begin -->\n"
         "| room | folders | may include | external | tests may also include |\n"
         "|---|---|---|---|---|\n"
         "| common | common | common | | |\n"  // line 5
         "| mapping | server/mapping | common, mapping | eigen | common |\n"
         "<!-- layering-table:end -->\n"
         "\n"
         "| family | include paths |\n"
         "|---|---|\n"
         "| eigen | `Eigen/...`, `unsupported/Eigen/...` |\n"  // line 11
         "| qt | `Q*` (a class header such as `<QWidget>`), `Qt*/...` |\n";
}

std::string Replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

std::string ErrorFor(const std::string& doc) {
  const auto rules = ParseRules(doc);
  return rules.ok() ? "(accepted)" : rules.error().message;
}

TEST(LayeringRulesTest, ReadsTheSmallTable) {
  const auto rules = ParseRules(SmallDoc());
  ASSERT_TRUE(rules.ok()) << rules.error().ToString();
  ASSERT_EQ(rules->rooms.size(), 2u);
  EXPECT_EQ(rules->rooms[1].name, "mapping");
  EXPECT_THAT(rules->rooms[1].folders, ElementsAre("server/mapping"));
  EXPECT_THAT(rules->rooms[1].may_include, ElementsAre("common", "mapping"));
  EXPECT_THAT(rules->rooms[1].external, ElementsAre("eigen"));
  EXPECT_THAT(rules->rooms[1].tests_may_include, ElementsAre("common"));
  EXPECT_TRUE(rules->rooms[0].external.empty());
  ASSERT_EQ(rules->families.size(), 2u);
  EXPECT_THAT(rules->families[0].patterns, ElementsAre("Eigen/...", "unsupported/Eigen/..."));
  EXPECT_THAT(rules->families[1].patterns, ElementsAre("Q*", "Qt*/..."));
}

TEST(LayeringRulesTest, ReadsTheRealTable) {
  const Rules rules = RealRules();
  ASSERT_NE(FindRoom(rules, "tools"), nullptr);
  EXPECT_THAT(FindRoom(rules, "tools")->may_include, ElementsAre("*"));
  ASSERT_NE(FindRoom(rules, "fuzz"), nullptr);
  EXPECT_TRUE(FindRoom(rules, "fuzz")->tests_may_include.empty());
  EXPECT_TRUE(Allows(FindRoom(rules, "transport")->external, "asio"));
  EXPECT_FALSE(Allows(FindRoom(rules, "mapping")->external, "asio"));
}

TEST(LayeringRulesTest, RefusesMalformedTables) {
  const std::string doc = SmallDoc();
  EXPECT_THAT(ErrorFor(Replaced(doc, "<!-- layering-table:end -->", "")),
              HasSubstr("no `<!-- layering-table:end -->` marker"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "<!-- layering-table:begin -->", "")),
              HasSubstr("no `<!-- layering-table:begin -->` marker"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| common | common | common | | |", "| common | common |")),
              HasSubstr("line 5: a room row has 5 columns"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "common, mapping |", "common, mappnig |")),
              HasSubstr("line 6: room `mapping` names unknown room `mappnig`"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| eigen | common |", "| eigne | common |")),
              HasSubstr("line 6: room `mapping` names unknown external family `eigne`"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "common, mapping |", "common, , mapping |")),
              HasSubstr("line 6: room `mapping`, column `may include`: an empty name"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "common, mapping |", "common, * |")),
              HasSubstr("`*` must stand alone"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| server/mapping |", "| common |")),
              HasSubstr("line 6: folder `common` belongs to two rooms"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| server/mapping |", "| /server/mapping/ |")),
              HasSubstr("is not a root-relative folder"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| room | folders |", "| room | folder |")),
              HasSubstr("line 3: the layering table's header must be"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| family | include paths |", "| families | paths |")),
              HasSubstr("no external family table"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "`Eigen/...`", "`Ei*gen/...`")),
              HasSubstr("line 11: family `eigen`: include-path pattern `Ei*gen/...`"));
  EXPECT_THAT(ErrorFor(Replaced(doc, "| qt |", "| eigen |")),
              HasSubstr("family `eigen` is defined twice"));
}

TEST(LayeringRulesTest, RoomIsTheLongestWholeComponentFolder) {
  const Rules rules = RealRules();
  const auto room_of = [&](const char* path) {
    const Room* room = RoomOf(rules, path);
    return room == nullptr ? std::string("(none)") : room->name;
  };
  EXPECT_EQ(room_of("server/app/run/x.cpp"), "app-run");
  EXPECT_EQ(room_of("common/world/w.h"), "world");
  EXPECT_EQ(room_of("common/testing/temp_files.h"), "common-testing");
  EXPECT_EQ(room_of("common/w.h"), "common");
  EXPECT_EQ(room_of("protocol/transport/y.h"), "transport");
  EXPECT_EQ(room_of("protocol/transportx/y.h"), "protocol");
  EXPECT_EQ(room_of("robot-client/virtual_nxt/virtual_brick.h"), "virtual-nxt");
  EXPECT_EQ(room_of("server/app/main.cpp"), "(none)");  // server/app itself is no room
  EXPECT_EQ(room_of("commonx/a.h"), "(none)");
  EXPECT_FALSE(FolderHolds("protocol/transport", "protocol/transportx/y.h"));
  EXPECT_TRUE(FolderHolds("protocol/transport", "protocol/transport/y.h"));
}

TEST(LayeringRulesTest, AngleIncludesMapToFamilies) {
  const Rules rules = RealRules();
  const auto family_of = [&](const char* header) {
    const Family* family = FamilyOf(rules, header);
    return family == nullptr ? std::string("(standard)") : family->name;
  };
  EXPECT_EQ(family_of("QWidget"), "qt");
  EXPECT_EQ(family_of("QtCore/qglobal.h"), "qt");
  EXPECT_EQ(family_of("boost/asio.hpp"), "asio");
  EXPECT_EQ(family_of("unsupported/Eigen/MatrixFunctions"), "eigen");
  EXPECT_EQ(family_of("png.h"), "png");
  EXPECT_EQ(family_of("gmock/gmock.h"), "gtest");
  EXPECT_EQ(family_of("vector"), "(standard)");
  EXPECT_EQ(family_of("sys/socket.h"), "(standard)");
  EXPECT_EQ(family_of("boostx/y.h"), "(standard)");
  EXPECT_EQ(family_of("Qt"), "(standard)");  // no uppercase after the Q, no folder
}

TEST(LayeringScanTest, ReadsIncludesWithTheirLines) {
  const auto includes = ScanIncludes(
      "// a comment\n"
      "#include \"a/b.h\"\n"
      "  #  include   <vector>  // why\n"
      "// #include \"commented.h\"\n"
      "int x; // #include <also_commented.h>\n"
      "#include_next <stdio.h>\n"
      "#include MACRO_HEADER\n"
      "#define X \"#include <not_a_directive.h>\"\n"
      "#include <QWidget>");
  ASSERT_EQ(includes.size(), 3u);
  EXPECT_EQ(includes[0].line, 2);
  EXPECT_EQ(Spelled(includes[0]), "\"a/b.h\"");
  EXPECT_EQ(includes[1].line, 3);
  EXPECT_EQ(Spelled(includes[1]), "<vector>");
  EXPECT_EQ(includes[2].line, 9);
  EXPECT_TRUE(includes[2].angled);
}

TEST(LayeringScanTest, TellsTestSources) {
  EXPECT_TRUE(IsTestSource("server/mapping/grid_test.cpp"));
  EXPECT_TRUE(IsTestSource("robot-client/nxt/virtual_nxt_fixture.h"));
  EXPECT_TRUE(IsTestSource("server/mapping/testing/fake_grid.h"));
  EXPECT_FALSE(IsTestSource("server/mapping/grid.cpp"));
  EXPECT_FALSE(IsTestSource("server/mapping/testing.h"));
  EXPECT_FALSE(IsTestSource("server/mapping/grid_test.h"));
}

TEST(LayeringScanTest, KnowsSourceFiles) {
  for (const char* name : {"a.h", "a.hpp", "a.cpp", "a.cc", "a.inc"})
    EXPECT_TRUE(IsSourceFile(name));
  for (const char* name : {"a.md", "a.txt", "CMakeLists.txt", "a.py"})
    EXPECT_FALSE(IsSourceFile(name));
}

}  // namespace
}  // namespace nxtmap::layering
