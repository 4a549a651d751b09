#include "problems/testsets/nist_dataset.h"

#include <gtest/gtest.h>

#include "cli_test_support.h"
#include "core/common/error.h"
#include "problems/testsets/nist_problem.h"

namespace suspopt {
namespace {

using testing::ReadFile;

std::string DataPath(const std::string& name) {
  return std::string(SUSPOPT_DATA_DIR) + "/nist/" + name + ".dat";
}

const std::string kMisra = ReadFile(DataPath("Misra1a"));
const std::string kNelson = ReadFile(DataPath("Nelson"));

struct CorruptFile {
  const char* label;
  std::string name;  // the file name (the dataset's name decides the model)
  std::string text;
  std::string message;  // expected after "PATH:"
};

void PrintTo(const CorruptFile& c, std::ostream* os) { *os << c.label; }

class CorruptNistTest : public ::testing::TestWithParam<CorruptFile> {};

TEST_P(CorruptNistTest, IsRefusedWithPathAndLine) {
  const CorruptFile& c = GetParam();
  const std::string path = testing::Scratch() + "/" + c.name + ".dat";
  testing::WriteFile(path, c.text);
  try {
    NistProblem(ReadNistDataset(path), 1);
    FAIL() << "accepted: " << c.label;
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":" + c.message, 0), 0u) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, CorruptNistTest,
    ::testing::Values(
        CorruptFile{"a row without its predictor", "Misra1a",
                    testing::Replaced(kMisra, "      10.07E0      77.6E0", "      10.07E0"),
                    "61: expected a data row of 2 numbers (y and 1 predictor), found 1 fields"},
        CorruptFile{
            "an extra column", "Misra1a",
            testing::Replaced(kMisra, "      10.07E0      77.6E0", "      10.07E0      77.6E0  3"),
            "61: expected a data row of 2 numbers"},
        CorruptFile{
            "a word in a row", "Misra1a",
            testing::Replaced(kMisra, "      10.07E0      77.6E0", "      10.07E0      77.6x"),
            "61: expected a finite number, got '77.6x'"},
        CorruptFile{"NaN in a row", "Misra1a",
                    testing::Replaced(kMisra, "      10.07E0      77.6E0", "      nan      77.6E0"),
                    "61: expected a finite number, got 'nan'"},
        CorruptFile{"a huge parameter index", "Misra1a",
                    testing::Replaced(kMisra, "  b1 =   500", "  b99999999999999999999 =   500"),
                    "41: expected a parameter label b1, b2, ..."},
        CorruptFile{"parameters out of order", "Misra1a",
                    testing::Replaced(kMisra, "  b2 =     0.0001", "  b3 =     0.0001"),
                    "42: parameters out of order"},
        CorruptFile{"a missing row", "Misra1a",
                    testing::Replaced(kMisra, "      10.07E0      77.6E0\r\n", ""),
                    " 13 data rows after 'Data:', the header states 14 observations"},
        CorruptFile{"a row too many", "Misra1a", kMisra + "  1.0  2.0\n",
                    "75: more data rows than the 14 observations"},
        CorruptFile{"no predictor count", "Misra1a",
                    testing::Replaced(kMisra, "1 Predictor Variable", "one predictor variable"),
                    "61: data before the header's 'N Predictor' line"},
        CorruptFile{"Nelson with one predictor", "Nelson",
                    testing::Replaced(kNelson, "2 Predictors", "1 Predictor"),
                    "61: expected a data row of 2 numbers"}));

TEST(NistDatasetTest, ADirectoryIsNotADataset) {
  try {
    ReadNistDataset("/tmp");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/tmp: is a directory, not a NIST dataset");
  }
}

}  // namespace
}  // namespace suspopt
