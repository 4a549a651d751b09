#include "core/io/csv_table.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "core/io/curves_output.h"
#include "core/kinematics/channel.h"
#include "test_support.h"

namespace suspopt {
namespace {

// Round trip: the channel table `analyze --out` writes reads back column by column, every value
// to the 12 significant digits written (infinite instant centres included).
TEST(CsvTableTest, AnalyzeOutputReadsBack) {
  const Mechanism mechanism = testing::LoadExample("mcpherson_front.yaml");
  SweepData sweep(TravelGrid::FromRange(mechanism.description().travel), true);
  RunSweep(mechanism, {}, sweep);
  const ChannelTable table = ComputeChannelTable(mechanism, sweep, ApplicableChannels(mechanism));
  const std::string path = testing::Scratch() + "/curves.csv";
  {
    std::ostringstream out;
    WriteCurvesCsv(table, out);
    testing::WriteFile(path, out.str());
  }
  const CsvTable read = ReadCsvTable(path);
  ASSERT_EQ(read.rows(), table.travel.size());
  EXPECT_EQ(read.lines.front(), 2);
  EXPECT_EQ(read.lines.back(), static_cast<int>(table.travel.size()) + 1);
  ASSERT_NE(read.Find("travel_mm"), nullptr);
  for (std::size_t c = 0; c < table.channels.size(); ++c) {
    const std::vector<double>* column = read.Find(table.channels[c].name);
    ASSERT_NE(column, nullptr) << table.channels[c].name;
    for (std::size_t i = 0; i < column->size(); ++i) {
      const double expected = table.columns[c][i];
      if (std::isinf(expected)) {
        EXPECT_EQ((*column)[i], expected);
      } else {
        EXPECT_NEAR((*column)[i], expected, 1e-11 * std::max(1.0, std::abs(expected)))
            << table.channels[c].name << " row " << i;
      }
    }
  }
  EXPECT_EQ(read.Find("no_such_column"), nullptr);
}

// Quoted names (RFC 4180) are names like any other; a file without a final newline is complete.
TEST(CsvTableTest, QuotedFieldsAndMissingFinalNewline) {
  const std::string path = testing::Scratch() + "/quoted.csv";
  testing::WriteFile(path, "\"travel_mm\",\"a,b\"\n-1,2.5\n0,\"3\"");
  const CsvTable read = ReadCsvTable(path);
  ASSERT_EQ(read.rows(), 2u);
  ASSERT_NE(read.Find("a,b"), nullptr);
  EXPECT_EQ((*read.Find("a,b"))[1], 3.0);
  EXPECT_EQ(read.lines[1], 3);
}

// Bad input: one InputError naming the file, the line and (for a field) the column.
TEST(CsvTableTest, BadInputIsOneClearError) {
  struct Case {
    const char* name;
    std::string text;
    std::string message;
  };
  const Case cases[] = {
      {"empty", "", "empty.csv: empty file: no header row"},
      {"header only", "travel_mm,dE_mm\n", "header only.csv: no data rows after the header"},
      {"text in a number", "travel_mm,dE_mm\n0,0\n1,abc\n",
       "text in a number.csv:3: dE_mm: 'abc' is not a number"},
      {"empty field", "travel_mm,dE_mm\n0,\n", "empty field.csv:2: dE_mm: '' is not a number"},
      {"trailing text", "travel_mm,dE_mm\n0,1.5mm\n",
       "trailing text.csv:2: dE_mm: '1.5mm' is not a number"},
      {"short record", "travel_mm,dE_mm\n0,1\n1\n",
       "short record.csv:3: 1 fields where the header has 2"},
      {"long record", "travel_mm,dE_mm\n0,1,2\n",
       "long record.csv:2: 3 fields where the header has 2"},
      {"duplicate name", "travel_mm,dE_mm,dE_mm\n0,1,2\n",
       "duplicate name.csv:1: column 'dE_mm' appears twice in the header"},
      {"empty name", "travel_mm,,dE_mm\n0,1,2\n",
       "empty name.csv:1: column 2 of the header has no name"},
      {"bad quote", "travel_mm,dE_mm\n0,\"1\"x\n", "bad quote.csv:2: malformed CSV"},
      {"unterminated quote", "travel_mm,dE_mm\n0,\"1\n", "unterminated quote.csv:2: malformed CSV"},
      {"control characters in a field", "travel_mm,dE_mm\n0,\x1b[2J\n",
       "control characters in a field.csv:2: dE_mm: '\\x1B[2J' is not a number"},
      {"control characters in a name", "travel_mm,\"d\x1b[2J\",\"d\x1b[2J\"\n0,1,2\n",
       "column 'd\\x1B[2J' appears twice in the header"},
      {"1001 columns",
       "travel_mm" +
           [] {
             std::string more;
             for (int c = 0; c < 1000; ++c) more += ",c" + std::to_string(c);
             return more;
           }() +
           "\n",
       "1001 columns.csv:1: more than 1000 fields in a record, the limit of a table"},
  };
  for (const Case& c : cases) {
    const std::string path = testing::Scratch() + "/" + c.name + ".csv";
    testing::WriteFile(path, c.text);
    try {
      ReadCsvTable(path);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(c.message), std::string::npos) << c.name << ": " << message;
      EXPECT_EQ(message.rfind(testing::Scratch(), 0), 0u) << c.name << ": " << message;
    }
  }
  EXPECT_THROW(ReadCsvTable(testing::Scratch() + "/missing.csv"), InputError);
}

// A byte-order mark (spreadsheets' "CSV UTF-8") is not part of the first column's name; the
// reader's own limits hold for a directory and a device.
TEST(CsvTableTest, AByteOrderMarkIsSkippedAndLimitsHold) {
  const CsvTable table = ParseCsvTable("\xEF\xBB\xBFtravel_mm,dE_mm\r\n0,1\r\n", "bom.csv");
  EXPECT_EQ(table.names, (std::vector<std::string>{"travel_mm", "dE_mm"}));
  EXPECT_EQ(table.columns[1], std::vector<double>{1.0});
  const auto message = [](const std::string& path) {
    try {
      ReadCsvTable(path);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(testing::Scratch()), testing::Scratch() + ": is a directory, not a CSV file");
  EXPECT_EQ(message("/dev/zero"), "/dev/zero: is a character device, not a CSV file");
}

}  // namespace
}  // namespace suspopt
