// A NIST StRD nonlinear regression dataset (the .dat files of problems/data/nist).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

#include "core/common/error.h"

namespace suspopt {

struct NistDataset {
  std::string name;                       // file name without .dat, e.g. "Misra1a"
  std::array<Eigen::VectorXd, 2> starts;  // start 1 (far), start 2 (near)
  Eigen::VectorXd certified;              // certified parameter values
  Eigen::VectorXd certified_sd;           // their standard deviations
  double certified_rss = 0.0;             // certified residual sum of squares
  Eigen::MatrixXd x;                      // observations × predictors (Nelson has two)
  Eigen::VectorXd y;

  int parameter_count() const { return static_cast<int>(certified.size()); }
  int observation_count() const { return static_cast<int>(y.size()); }
};

// Reads a NIST StRD .dat file: the parameter lines "bK = start1 start2 certified sd", the certified
// residual sum of squares, the header counts of predictors, parameters and observations and the
// data after the "Data:" line: every row has 1 + predictors finite numbers and nothing else, and
// there are as many rows as observations. Throws InputError naming the file
// and line when a part is missing or malformed.
NistDataset ReadNistDataset(const std::string& path);

// The same from the text of such a file; `path` names it in messages and its file name (less
// ".dat") is the dataset's name.
NistDataset ParseNistDataset(std::string_view text, const std::string& path);

// Log relative error of `estimate` against the certified values: the minimum over parameters of
// −log10(|b − b_cert| / |b_cert|), clipped to [0, 11] (11 for an exact match).
double LogRelativeError(const Eigen::VectorXd& estimate, const Eigen::VectorXd& certified);

}  // namespace suspopt
