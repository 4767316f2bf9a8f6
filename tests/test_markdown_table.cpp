// The one Markdown table writer: header, alignment rule, rows, empty cells, and a row of the wrong width
// refused as a programming error.
#include <stdexcept>

#include <gtest/gtest.h>

#include "harness/io/markdown_table.hpp"

using rgbd::MarkdownTable;

TEST(MarkdownTable, WritesHeaderRuleAndRows) {
  MarkdownTable t({"method", "ATE [cm]", "note"}, "lrl");
  EXPECT_EQ(t.rows(), 0u);
  t.row({"icp", "1.25", "a, b"}).row({"ndt", "–", ""});
  EXPECT_EQ(t.rows(), 2u);
  EXPECT_EQ(t.str(),
            "| method | ATE [cm] | note |\n"
            "|---|---:|---|\n"
            "| icp | 1.25 | a, b |\n"
            "| ndt | – | |\n");
}

TEST(MarkdownTable, AHeaderAloneIsATableWithoutRows) { EXPECT_EQ(MarkdownTable({"a"}, "r").str(), "| a |\n|---:|\n"); }

TEST(MarkdownTable, AMismatchIsAProgrammingError) {
  EXPECT_THROW(MarkdownTable({"a", "b"}, "l"), std::logic_error);
  EXPECT_THROW(MarkdownTable({"a"}, "c"), std::logic_error);
  MarkdownTable t({"a", "b"}, "lr");
  EXPECT_THROW(t.row({"only one"}), std::logic_error);
  EXPECT_EQ(t.rows(), 0u);
}
