// The layering check on the real tree (the test that matters) and on a small synthetic tree
// (the test of the test: it reports exactly what it should, where it should).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include "common/testing/temp_files.h"
#include "tests/layering/layering_check.h"

namespace nxtmap::layering {

// gtest prints a Violation in a failed comparison the way the check reports it, not as bytes.
void PrintTo(const Violation& violation, std::ostream* out) { *out << ToString(violation); }

namespace {

namespace fs = std::filesystem;
using ::testing::UnorderedElementsAreArray;

// "how many of each kind", so a long failure list starts with the overview.
std::string CountsByRule(const std::vector<Violation>& violations) {
  std::map<std::string, int> counts;
  for (const Violation& violation : violations) ++counts[violation.rule];
  std::string text;
  for (const auto& [rule, count] : counts)
    text += "  " + std::to_string(count) + "x " + rule + "\n";
  return text;
}

TEST(LayeringTest, RealTreeHasNoViolation) {
  const auto violations = Check(NXTMAP_SOURCE_DIR);
  ASSERT_TRUE(violations.ok()) << violations.error().ToString();
  EXPECT_TRUE(violations->empty())
      << violations->size() << " includes or files break docs/layering.md:\n"
      << CountsByRule(*violations) << "\n"
      << Report(*violations);
}

void WriteFile(const fs::path& root, const std::string& path, const std::string& text) {
  fs::create_directories((root / path).parent_path());
  std::ofstream(root / path, std::ios::binary) << text;
}

// The real table over a handful of files, each include on a known line.
fs::path MakeSyntheticTree() {
  const fs::path root = test_support::FreshTempDir("nxtmap_layering", "synthetic");
  fs::create_directories(root / "docs");
  fs::copy_file(fs::path(NXTMAP_SOURCE_DIR) / "docs" / "layering.md",
                root / "docs" / "layering.md");
  WriteFile(root, "protocol/codec.h", "#pragma once\n");
  WriteFile(root, "server/mapping/a.h", "#pragma once\n");
  WriteFile(root, "server/mapping/a.cpp",
            "// mapping stands on common alone\n"             // 1
            "#include \"protocol/codec.h\"\n"                 // 2: a forbidden room
            "#include <vector>\n"                             // 3: the standard library
            "#  include <boost/asio.hpp>\n"                   // 4: a forbidden family
            "// #include \"gui/w.h\"\n"                       // 5: a comment
            "#include \"server/mapping/a.h\"  // own room\n"  // 6: its own room
            "#include <Eigen/Core>\n"                         // 7: mapping may use eigen
            "#include \"common/testing/temp_files.h\"\n"      // 8: test support, not a test
            "#include <gtest/gtest.h>\n");                    // 9: idem
  WriteFile(root, "server/mapping/x_test.cpp",
            "#include \"common/testing/temp_files.h\"\n"
            "#include <gtest/gtest.h>\n"
            "#include \"protocol/codec.h\"\n");  // 3: tests of mapping get common-testing only
  WriteFile(root, "server/mapping/kernels.inc", "\n");
  WriteFile(root, "server/mapping/k.cpp",
            "#include \"kernels.inc\"\n"           // beside the file
            "#include \"generated_version.h\"\n"   // nowhere: the room's own
            "#include \"server/app/loose.h\"\n");  // 3: a header of no room
  WriteFile(root, "common/b.h",
            "#pragma once\n#include \"common/c.h\"\n#include <yaml-cpp/yaml.h>\n");
  WriteFile(root, "common/c.h", "#pragma once\n");
  WriteFile(root, "common/testing/temp_files.h", "#pragma once\n#include <gtest/gtest.h>\n");
  WriteFile(root, "gui/w.cpp",
            "#include <QWidget>\n#include <QtCore/qglobal.h>\n#include \"server/mapping/a.h\"\n");
  WriteFile(root, "server/app/loose.h", "#include <boost/asio.hpp>\n");
  WriteFile(root, "tools/t.cpp",
            "#include \"gui/w.h\"\n#include <QWidget>\n#include <boost/asio.hpp>\n");
  WriteFile(root, "build/gen/z.cpp", "#include <QWidget>\n");  // a build tree: not scanned
  return root;
}

TEST(LayeringTest, SyntheticTreeReportsExactlyTheForbiddenIncludes) {
  const fs::path root = MakeSyntheticTree();
  const auto violations = Check(root);
  fs::remove_all(root);
  ASSERT_TRUE(violations.ok()) << violations.error().ToString();

  const std::vector<Violation> expected = {
      {"server/app/loose.h", 0, "", "", "file belongs to no room"},
      {"server/mapping/a.cpp", 2, "\"protocol/codec.h\"", "mapping",
       "room mapping may not include room protocol"},
      {"server/mapping/a.cpp", 4, "<boost/asio.hpp>", "mapping",
       "room mapping may not include external family asio"},
      {"server/mapping/a.cpp", 8, "\"common/testing/temp_files.h\"", "mapping",
       "room mapping may not include room common-testing"},
      {"server/mapping/a.cpp", 9, "<gtest/gtest.h>", "mapping",
       "room mapping may not include external family gtest"},
      {"server/mapping/k.cpp", 3, "\"server/app/loose.h\"", "mapping",
       "room mapping may not include server/app/loose.h, which belongs to no room"},
      {"server/mapping/x_test.cpp", 3, "\"protocol/codec.h\"", "mapping",
       "room mapping may not include room protocol"},
  };
  EXPECT_THAT(*violations, UnorderedElementsAreArray(expected)) << Report(*violations);
  // Files in path order, includes in line order: what a developer reads top to bottom.
  EXPECT_EQ(*violations, expected) << Report(*violations);
}

TEST(LayeringTest, ReportsOneReadableLineAViolation) {
  const std::vector<Violation> violations = {
      {"server/mapping/a.cpp", 2, "\"protocol/codec.h\"", "mapping",
       "room mapping may not include room protocol"},
      {"server/app/main.cpp", 0, "", "", "file belongs to no room"},
  };
  EXPECT_EQ(Report(violations),
            "server/mapping/a.cpp:2: #include \"protocol/codec.h\": room mapping may not include "
            "room protocol\n"
            "server/app/main.cpp: file belongs to no room\n");
}

TEST(LayeringTest, MissingTableIsAnError) {
  const fs::path root = test_support::FreshTempDir("nxtmap_layering", "no_table");
  fs::create_directories(root);
  const auto violations = Check(root);
  fs::remove_all(root);
  ASSERT_FALSE(violations.ok());
  EXPECT_THAT(violations.error().message, ::testing::HasSubstr("docs/layering.md"));
}

}  // namespace
}  // namespace nxtmap::layering
