// An axle's sweep table: the rows in order with missing columns at 0, and the refusals, each one
// line naming the file (and the line and column where there is one).
#include "core/io/axle_sweep_table.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/common/error.h"
#include "core/io/csv_table.h"
#include "test_support.h"

namespace suspopt {
namespace {

TEST(AxleSweepTableTest, ReadsTheRowsInOrderWithMissingColumnsAtZero) {
  const AxlePath path = AxleSweepOf(
      ParseCsvTable("rack_mm,travel_mm_left,other\n5,1,9\n0,0,9\n-5,-1,9\n", "sweep.csv"), true);
  EXPECT_EQ(path.kind, "table");
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path.design_index, 1u);
  EXPECT_EQ(path.positions[0].rack_mm, 5.0);
  EXPECT_EQ(path.positions[0].travel_left_mm, 1.0);
  EXPECT_EQ(path.positions[0].travel_right_mm, 0.0);
  EXPECT_EQ(path.positions[2].travel_left_mm, -1.0);
}

TEST(AxleSweepTableTest, TheWrittenTableReadsBackToTheSameValues) {
  const std::vector<AxleInput> positions = {
      {.travel_left_mm = 0.0, .travel_right_mm = 0.0, .rack_mm = 0.0},
      {.travel_left_mm = 1.0 / 3.0, .travel_right_mm = -12.5, .rack_mm = 1e-7},
      {.travel_left_mm = -40.0, .travel_right_mm = 40.0, .rack_mm = -3.25}};
  const AxlePath path =
      AxleSweepOf(ParseCsvTable(AxleSweepTableText(positions), "sweep.csv"), true);
  ASSERT_EQ(path.size(), positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    EXPECT_EQ(path.positions[i].travel_left_mm, positions[i].travel_left_mm);
    EXPECT_EQ(path.positions[i].travel_right_mm, positions[i].travel_right_mm);
    EXPECT_EQ(path.positions[i].rack_mm, positions[i].rack_mm);
  }
}

TEST(AxleSweepTableTest, RefusesWithOneLine) {
  struct Refusal {
    std::string text;
    bool steers;
    std::string message;
  };
  const std::vector<Refusal> cases = {
      {"a,b\n0,0\n", true, "sweep.csv: sweep: none of the columns travel_mm_left"},
      {"travel_mm_left\n1\n2\n", true, "sweep.csv: sweep: no position is the design position"},
      {"travel_mm_left\n0\ninf\n", true, "sweep.csv:3: travel_mm_left: inf is not a finite input"},
      {"rack_mm\n0\n1e9\n", true, "sweep.csv:3: rack_mm: 1e+09 is not a finite input within"},
      {"travel_mm_left,rack_mm\n0,0\n0,20\n0,40\n", false,
       "sweep.csv:3: rack_mm: the axle has no rack"},
      {testing::DesignRows(1000001), true,
       "sweep.csv: sweep: 1000001 rows, more than the 1000000 positions a sweep may have"},
  };
  for (const auto& [text, steers, message] : cases) {
    try {
      AxleSweepOf(ParseCsvTable(text, "sweep.csv"), steers);
      ADD_FAILURE() << message << ": accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace suspopt
