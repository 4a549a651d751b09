// libFuzzer target: the NIST StRD dataset reader and the problem built from it. Any input gives a
// problem or an InputError; every other exception, a crash, a hang or a leak is a bug.
#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/common/error.h"
#include "problems/testsets/nist_dataset.h"
#include "problems/testsets/nist_problem.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // The name decides the model: Misra1a (one predictor) for most seeds.
    const suspopt::NistProblem problem(suspopt::ParseNistDataset(text, "Misra1a.dat"), 1);
    Eigen::VectorXd residuals(problem.residual_count());
    Eigen::VectorXd jacobian(problem.residual_count() * problem.parameter_count());
    const Eigen::VectorXd start = problem.start();
    problem.Residuals(start.data(), residuals.data(), jacobian.data());
  } catch (const suspopt::InputError&) {
  }
  return 0;
}
