#include "core/io/internal/gnuplot.h"

#include <gtest/gtest.h>

#include "core/common/error.h"
#include "core/io/internal/csv.h"

namespace suspopt {
namespace {

TEST(GnuplotTest, StringsAreLiteralsOnOneLine) {
  EXPECT_EQ(GnuplotString("it's"), "'it''s'");
  EXPECT_EQ(GnuplotString("a\n!id"), "'a?!id'");
  EXPECT_EQ(GnuplotLabel("a_b{c}"), "'a\\_b\\{c\\}'");
}

// What gnuplot draws shows the text as written, and nothing in it is run.
TEST(GnuplotTest, RendersHostileTitlesAsText) {
  const std::string title = "x' . system('echo INJECTED') . '`echo INJECTED`";
  const std::string svg = RenderGnuplot("set terminal svg\nset title " + GnuplotString(title) +
                                        " noenhanced\nplot x\n");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<text>" + title + "</text>"), std::string::npos);
}

TEST(GnuplotTest, AFailingScriptIsAnError) {
  try {
    RenderGnuplot("set terminal svg\nplot no_such_function(x)\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("gnuplot failed:"), std::string::npos) << e.what();
  }
}

TEST(CsvFieldTest, QuotesPerRfc4180) {
  EXPECT_EQ(CsvField("plain"), "plain");
  EXPECT_EQ(CsvField("a,b"), "\"a,b\"");
  EXPECT_EQ(CsvField("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(CsvField("two\nlines"), "\"two\nlines\"");
  EXPECT_EQ(CsvField("cr\r"), "\"cr\r\"");
  EXPECT_EQ(CsvField(" padded"), "\" padded\"");
  EXPECT_EQ(CsvField(""), "");
}

}  // namespace
}  // namespace suspopt
