// The summary.json reader: well-formed files of any shape parse; broken ones say where.

#include "json_scan.hpp"

#include <gtest/gtest.h>

namespace formsim::render {
namespace {

TEST(JsonScanTest, ReadsNestedObjectsArraysAndEscapes) {
  JsonValue root;
  std::string error;
  ASSERT_TRUE(parseJson(R"({"scenario": "case \"1\"", "n": -1.5e2, "ok": true, "none": null,
    "faults": [{"kind": "link_loss", "t_start": 10, "t_end": 20.5}, {"kind": "delay", "t_start": 3}],
    "name": "\u00e9t\u00e9"})",
                        root, error))
      << error;
  EXPECT_EQ(root.stringOr("scenario", ""), "case \"1\"");
  EXPECT_DOUBLE_EQ(root.numberOr("n", 0.0), -150.0);
  EXPECT_EQ(root.stringOr("name", ""), "été");
  const JsonValue* faults = root.find("faults");
  ASSERT_NE(faults, nullptr);
  ASSERT_EQ(faults->items.size(), 2u);
  EXPECT_DOUBLE_EQ(faults->items[0].numberOr("t_end", -1.0), 20.5);
  EXPECT_DOUBLE_EQ(faults->items[1].numberOr("t_end", -1.0), -1.0);
  EXPECT_EQ(root.numberOr("scenario", 7.0), 7.0);  // wrong type: the fallback
}

TEST(JsonScanTest, BrokenFilesReportLineAndColumn) {
  JsonValue root;
  std::string error;
  EXPECT_FALSE(parseJson("{\n  \"a\": 1,\n  \"b\" 2\n}", root, error));
  EXPECT_NE(error.find("line 3"), std::string::npos) << error;
  EXPECT_FALSE(parseJson("[1, 2", root, error));
  EXPECT_FALSE(parseJson("{} extra", root, error));
}

}  // namespace
}  // namespace formsim::render
