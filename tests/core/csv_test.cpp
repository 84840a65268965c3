#include "cmcl/core/csv.hpp"
#include "cmcl/core/input_error.hpp"

#include <gtest/gtest.h>

namespace cmcl::csv {
namespace {

TEST(Csv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(field("env1_00"), "env1_00");
  EXPECT_EQ(field(""), "");
  EXPECT_EQ(field("1.5"), "1.5");
  EXPECT_EQ(field("a,b"), "\"a,b\"");
  EXPECT_EQ(field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(field("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(field("cr\r"), "\"cr\r\"");
  EXPECT_EQ(field(" padded"), "\" padded\"");
  EXPECT_EQ(line({"a", "b,c", ""}), "a,\"b,c\",\n");
}

TEST(Csv, WhatIsWrittenReadsBackAsItWas) {
  const std::vector<std::vector<std::string>> rows = {{"scenario", "value"}, {"a,b", "1"}, {"\"quoted\"", ""},
                                                      {"multi\nline", "x"},  {"", ""},     {" lead", "trail "}};
  std::string text;
  for (const auto& r : rows) text += line(r);
  const auto records = parse(text, "t.csv");
  ASSERT_EQ(records.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(records[i].fields, rows[i]) << i;
  // Records start on their own lines: the multi-line field takes two.
  EXPECT_EQ(records[3].line, 4);
  EXPECT_EQ(records[4].line, 6);
}

TEST(Csv, ReadsCrlfSkipsEmptyLinesAndCommentsWhenAsked) {
  const auto records = parse("a,b\r\n\r\n# note\r\n1,2\r\n", "t.csv", true);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].fields, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(records[1].fields, (std::vector<std::string>{"1", "2"}));
  EXPECT_EQ(records[1].line, 4);
  // Without comments a '#' line is a record.
  EXPECT_EQ(parse("# note\n", "t.csv").front().fields, (std::vector<std::string>{"# note"}));
  // A last line ending in CR alone.
  EXPECT_EQ(parse("a,b\r", "t.csv").front().fields, (std::vector<std::string>{"a", "b"}));
  // A trailing comma is an empty last field.
  EXPECT_EQ(parse("1,2,\n", "t.csv").front().fields, (std::vector<std::string>{"1", "2", ""}));
}

TEST(Csv, BadQuotingIsAnInputErrorWithItsLine) {
  try {
    parse("a,b\n1,\"open\n", "t.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:2: a quoted field is not closed");
  }
  try {
    parse("a\n\"x\"y,1\n", "t.csv");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "t.csv:2: text after the closing quote of a field");
  }
}

TEST(Csv, FixedWritesDecimalsAsPrintf) {
  EXPECT_EQ(fixed(1.23456, 3), "1.235");
  EXPECT_EQ(fixed(-0.0, 1), "-0.0");
  EXPECT_EQ(fixed(1e300, 2).size(), 304u);
}

}  // namespace
}  // namespace cmcl::csv
