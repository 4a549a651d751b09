#include "core/common/names.h"

#include <gtest/gtest.h>

#include "core/common/internal/utf8.h"

namespace suspopt {
namespace {

struct NameCase {
  const char* label;
  std::string name;
  const char* problem;  // expected in the problem; "" when valid
};

void PrintTo(const NameCase& c, std::ostream* os) { *os << c.label; }

class PartNameTest : public ::testing::TestWithParam<NameCase> {};

// `problem` is empty where the case expects a valid name, else holds the expected text.
void ExpectProblem(const std::string& problem, const NameCase& c) {
  if (*c.problem == '\0') {
    EXPECT_EQ(problem, "");
  } else {
    EXPECT_NE(problem.find(c.problem), std::string::npos) << problem;
  }
}

TEST_P(PartNameTest, FollowsTheRules) {
  ExpectProblem(PartNameProblem(GetParam().name), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Table, PartNameTest,
    ::testing::Values(
        NameCase{"identifier", "lower_arm-2", ""}, NameCase{"64 bytes", std::string(64, 'a'), ""},
        NameCase{"65 bytes", std::string(65, 'a'), "65 bytes long"},
        NameCase{"empty", "", "the name is empty"}, NameCase{"dot", "lower.arm", "contains '.'"},
        NameCase{"newline", "a\nb", "contains '\\n'"}, NameCase{"quote", "a'b", "contains '''"},
        NameCase{"backtick", "a`b", "contains '`'"}, NameCase{"bang", "!a", "contains '!'"},
        NameCase{"non-ASCII",
                 "r\xC3\xA4"
                 "d",
                 "contains '\\xC3'"}));

class MechanismNameTest : public ::testing::TestWithParam<NameCase> {};

TEST_P(MechanismNameTest, FollowsTheRules) {
  ExpectProblem(MechanismNameProblem(GetParam().name), GetParam());
}

INSTANTIATE_TEST_SUITE_P(
    Table, MechanismNameTest,
    ::testing::Values(NameCase{"free text", "FS 2026: rear (v2) 'final' \"x\" `y` $(z) !w", ""},
                      NameCase{"UTF-8", "Hinterachse \xC3\xA4 \xE2\x80\x94 \xF0\x9F\x9A\x97", ""},
                      NameCase{"128 bytes", std::string(128, 'n'), ""},
                      NameCase{"129 bytes", std::string(129, 'n'), "129 bytes long"},
                      NameCase{"empty", "", "is empty"},
                      NameCase{"newline", "a\n!id", "control character"},
                      NameCase{"carriage return", "a\rb", "control character"},
                      NameCase{"tab", "a\tb", "control character"},
                      NameCase{"escape", "a\x1b[31m", "control character"},
                      NameCase{"DEL", "a\x7f", "control character"},
                      NameCase{"C1 control", "a\xC2\x85", "control character"},
                      NameCase{"line separator", "a\xE2\x80\xA8", "control character"},
                      NameCase{"bidi override", "a\xE2\x80\xAE", "control character"},
                      NameCase{"invalid UTF-8", "a\xFF", "not valid UTF-8"}));

// Printable keeps text on its line and cuts it; a cut never splits a UTF-8 sequence.
TEST(QuotedTest, PrintableEscapesAndCuts) {
  EXPECT_EQ(Printable("a\x1b[2Jb\r\n", 100), "a\\x1B[2Jb\\r\\n");
  EXPECT_EQ(Printable("x\xE2\x80\xAEy", 100), "x\\xE2\\x80\\xAEy");  // right-to-left override
  EXPECT_EQ(Printable(std::string(500, 'x'), 10), std::string(10, 'x') + "...");
  EXPECT_EQ(Printable("\xC3\xA4\xC3\xA4\xC3\xA4", 3), "\xC3\xA4\xC3\xA4...");
  EXPECT_EQ(Printable("", 10), "");
}

TEST(TextProblemTest, NamesWhatItChecks) {
  EXPECT_EQ(TextProblem("HS71", "problem", 256), "");
  EXPECT_EQ(TextProblem("", "problem", 256), "the problem is empty");
  EXPECT_EQ(TextProblem(std::string(300, 'p'), "problem", 256),
            "the problem is 300 bytes long, more than the limit of 256");
  EXPECT_NE(TextProblem("a\nb", "start", 256).find("the start 'a\\nb' contains a control"),
            std::string::npos);
  EXPECT_NE(TextProblem("a\xFF", "solver", 256).find("is not valid UTF-8"), std::string::npos);
}

TEST(QuotedTest, KeepsAMessageOnOneLine) {
  EXPECT_EQ(Quoted("plain"), "'plain'");
  EXPECT_EQ(Quoted("a\nb\tc\x1b"), "'a\\nb\\tc\\x1B'");
  EXPECT_EQ(Quoted("\xFF"), "'\\xFF'");
  const std::string shown = std::string(1, '\'') + std::string(60, 'x') + "...'";
  EXPECT_EQ(Quoted(std::string(100, 'x')), shown);
  EXPECT_EQ(OneLine("a\nb\xE2\x80\xA8"
                    "c"),
            "a?b?c");
}

struct Utf8Case {
  const char* label;
  std::string text;
  int invalid_at;  // -1: valid
};

void PrintTo(const Utf8Case& c, std::ostream* os) { *os << c.label; }

class Utf8Test : public ::testing::TestWithParam<Utf8Case> {};

TEST_P(Utf8Test, IsValidatedStrictly) {
  const auto at = FirstInvalidUtf8(GetParam().text);
  if (GetParam().invalid_at < 0) {
    EXPECT_FALSE(at.has_value());
  } else {
    ASSERT_TRUE(at.has_value());
    EXPECT_EQ(*at, static_cast<std::size_t>(GetParam().invalid_at));
  }
}

INSTANTIATE_TEST_SUITE_P(Table, Utf8Test,
                         ::testing::Values(Utf8Case{"ASCII", "abc", -1},
                                           Utf8Case{"2 bytes", "a\xC3\xA4", -1},
                                           Utf8Case{"3 bytes", "\xE2\x82\xAC", -1},
                                           Utf8Case{"4 bytes", "\xF0\x9F\x9A\x97", -1},
                                           Utf8Case{"U+10FFFF", "\xF4\x8F\xBF\xBF", -1},
                                           Utf8Case{"overlong slash", "a\xC0\xAF", 1},
                                           Utf8Case{"overlong 3 bytes", "\xE0\x80\xAF", 0},
                                           Utf8Case{"overlong 4 bytes", "\xF0\x80\x80\xAF", 0},
                                           Utf8Case{"surrogate", "ab\xED\xA0\x80", 2},
                                           Utf8Case{"above U+10FFFF", "\xF4\x90\x80\x80", 0},
                                           Utf8Case{"lone continuation", "\x80", 0},
                                           Utf8Case{"truncated", "abc\xE2\x82", 3},
                                           Utf8Case{"F8 lead", "\xF8", 0}));

}  // namespace
}  // namespace suspopt
