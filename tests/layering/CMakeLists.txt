# tests/layering: the include layering of docs/layering.md, checked over the whole tree.
if(BUILD_TESTING)
  nxtmap_add_test(NAME layering_test
    SOURCES layering_test.cpp layering_rules_test.cpp layering_check.cpp layering_rules.cpp
            rules_match.cpp include_scan.cpp markdown_table.cpp
    LIBS nxtmap_common
    LABELS layering)
endif()

# The whole check under one plain name, so `ctest -R layering` finds it as well.
if(BUILD_TESTING)
  add_test(NAME layering COMMAND layering_test --gtest_filter=LayeringTest.RealTreeHasNoViolation)
endif()
