#include "problems/testsets/nist_problem.h"

#include <cmath>
#include <numbers>
#include <unsupported/Eigen/AutoDiff>

#include "core/common/error.h"

namespace suspopt {
namespace {

enum Model {
  kBennett5,
  kBoxBOD,
  kChwirut,
  kDanWood,
  kENSO,
  kEckerle4,
  kGauss,
  kRationalCubic,
  kKirby2,
  kLanczos,
  kMGH09,
  kMGH10,
  kMGH17,
  kMisra1a,
  kMisra1b,
  kMisra1c,
  kMisra1d,
  kNelson,
  kRat42,
  kRat43,
  kRoszman1,
};

struct ModelInfo {
  const char* dataset;
  Model model;
  int parameters;
};

constexpr ModelInfo kModels[] = {
    {"Bennett5", kBennett5, 3}, {"BoxBOD", kBoxBOD, 2},       {"Chwirut1", kChwirut, 3},
    {"Chwirut2", kChwirut, 3},  {"DanWood", kDanWood, 2},     {"ENSO", kENSO, 9},
    {"Eckerle4", kEckerle4, 3}, {"Gauss1", kGauss, 8},        {"Gauss2", kGauss, 8},
    {"Gauss3", kGauss, 8},      {"Hahn1", kRationalCubic, 7}, {"Kirby2", kKirby2, 5},
    {"Lanczos1", kLanczos, 6},  {"Lanczos2", kLanczos, 6},    {"Lanczos3", kLanczos, 6},
    {"MGH09", kMGH09, 4},       {"MGH10", kMGH10, 3},         {"MGH17", kMGH17, 5},
    {"Misra1a", kMisra1a, 2},   {"Misra1b", kMisra1b, 2},     {"Misra1c", kMisra1c, 2},
    {"Misra1d", kMisra1d, 2},   {"Nelson", kNelson, 3},       {"Rat42", kRat42, 3},
    {"Rat43", kRat43, 4},       {"Roszman1", kRoszman1, 4},   {"Thurber", kRationalCubic, 7},
};

// The certified models of the StRD pages, templated for automatic differentiation.
template <typename T>
T Evaluate(Model model, const T* b, const double* xs) {
  using std::atan2, std::cos, std::exp, std::log, std::sin, std::sqrt;
  const double x = xs[0];
  const double pi = std::numbers::pi;
  switch (model) {
    case kBennett5:
      return b[0] * exp(-log(b[1] + x) / b[2]);  // b1 (b2 + x)^(−1/b3)
    case kBoxBOD:
      return b[0] * (1.0 - exp(-b[1] * x));
    case kChwirut:
      return exp(-b[0] * x) / (b[1] + b[2] * x);
    case kDanWood:
      return b[0] * exp(b[1] * std::log(x));  // b1 x^b2
    case kENSO:
      return b[0] + b[1] * cos(2.0 * pi * x / 12.0) + b[2] * sin(2.0 * pi * x / 12.0) +
             b[4] * cos(2.0 * pi * x / b[3]) + b[5] * sin(2.0 * pi * x / b[3]) +
             b[7] * cos(2.0 * pi * x / b[6]) + b[8] * sin(2.0 * pi * x / b[6]);
    case kEckerle4:
      return (b[0] / b[1]) * exp(-0.5 * ((x - b[2]) / b[1]) * ((x - b[2]) / b[1]));
    case kGauss:
      return b[0] * exp(-b[1] * x) + b[2] * exp(-(x - b[3]) * (x - b[3]) / (b[4] * b[4])) +
             b[5] * exp(-(x - b[6]) * (x - b[6]) / (b[7] * b[7]));
    case kRationalCubic:
      return (b[0] + b[1] * x + b[2] * x * x + b[3] * x * x * x) /
             (1.0 + b[4] * x + b[5] * x * x + b[6] * x * x * x);
    case kKirby2:
      return (b[0] + b[1] * x + b[2] * x * x) / (1.0 + b[3] * x + b[4] * x * x);
    case kLanczos:
      return b[0] * exp(-b[1] * x) + b[2] * exp(-b[3] * x) + b[4] * exp(-b[5] * x);
    case kMGH09:
      return b[0] * (x * x + x * b[1]) / (x * x + x * b[2] + b[3]);
    case kMGH10:
      return b[0] * exp(b[1] / (x + b[2]));
    case kMGH17:
      return b[0] + b[1] * exp(-x * b[3]) + b[2] * exp(-x * b[4]);
    case kMisra1a:
      return b[0] * (1.0 - exp(-b[1] * x));
    case kMisra1b: {  // b1 (1 − (1 + b2 x / 2)^−2), without pow (which nested AutoDiff lacks)
      const T u = 1.0 + b[1] * x / 2.0;
      return b[0] * (1.0 - 1.0 / (u * u));
    }
    case kMisra1c:
      return b[0] * (1.0 - 1.0 / sqrt(1.0 + 2.0 * b[1] * x));  // b1 (1 − (1 + 2 b2 x)^−1/2)
    case kMisra1d:
      return b[0] * b[1] * x / (1.0 + b[1] * x);  // b1 b2 x (1 + b2 x)^−1
    case kNelson:
      return b[0] - b[1] * x * exp(-b[2] * xs[1]);
    case kRat42:
      return b[0] / (1.0 + exp(b[1] - b[2] * x));
    case kRat43:
      return b[0] / exp(log(1.0 + exp(b[1] - b[2] * x)) / b[3]);
    case kRoszman1:
      // arctan[b3/(x − b4)] on the branch (0, π), which the certified values need (x < b4 here).
      return b[0] - b[1] * x - atan2(b[2], x - b[3]) / pi;
  }
  return T(0.0);
}

}  // namespace

const std::vector<std::string>& NistDatasetNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const ModelInfo& m : kModels) n.emplace_back(m.dataset);
    return n;
  }();
  return names;
}

NistProblem::NistProblem(NistDataset dataset, int start)
    : dataset_(std::move(dataset)), start_(start), model_(-1) {
  for (const ModelInfo& m : kModels) {
    if (dataset_.name == m.dataset) {
      const int predictors = m.model == kNelson ? 2 : 1;
      if (dataset_.x.cols() != predictors) {
        throw InputError(dataset_.name + ": the model has " + std::to_string(predictors) +
                         " predictor(s), the file " + std::to_string(dataset_.x.cols()));
      }
      if (m.parameters != dataset_.parameter_count()) {
        throw InputError(dataset_.name + ": the model has " + std::to_string(m.parameters) +
                         " parameters, the file " + std::to_string(dataset_.parameter_count()));
      }
      model_ = static_cast<int>(m.model);
    }
  }
  if (model_ < 0) throw InputError("'" + dataset_.name + "' is not one of the 27 NIST StRD models");
  if (start != 1 && start != 2) throw InputError(dataset_.name + ": start must be 1 or 2");
}

bool NistProblem::Residuals(const double* b, double* residuals, double* jacobian) const {
  const auto model = static_cast<Model>(model_);
  const int p = parameter_count();
  const bool log_y = model == kNelson;
  using Dual = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1>>;
  std::array<Dual, 9> duals;
  if (jacobian != nullptr) {
    for (int k = 0; k < p; ++k) duals[static_cast<std::size_t>(k)] = Dual(b[k], p, k);
  }
  for (int i = 0; i < residual_count(); ++i) {
    // Only Nelson has a second predictor; the constructor checked the columns.
    const double xs[2] = {dataset_.x(i, 0), model == kNelson ? dataset_.x(i, 1) : 0.0};
    const double y = log_y ? std::log(dataset_.y(i)) : dataset_.y(i);
    if (jacobian == nullptr) {
      residuals[i] = y - Evaluate<double>(model, b, xs);
    } else {
      const Dual f = Evaluate<Dual>(model, duals.data(), xs);
      residuals[i] = y - f.value();
      for (int k = 0; k < p; ++k) jacobian[i * p + k] = -f.derivatives()(k);
    }
    if (!std::isfinite(residuals[i])) return false;
  }
  return true;
}

bool NistProblem::LagrangianHessian(const double* b, double objective_factor,
                                    const double* /*multipliers*/, double* hessian) const {
  const auto model = static_cast<Model>(model_);
  const int p = parameter_count();
  using Inner = Eigen::AutoDiffScalar<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1>>;
  using Outer = Eigen::AutoDiffScalar<Eigen::Matrix<Inner, Eigen::Dynamic, 1, 0, 9, 1>>;
  std::array<Outer, 9> duals;
  for (int k = 0; k < p; ++k) {
    Outer& d = duals[static_cast<std::size_t>(k)];
    d.value() = Inner(b[k], p, k);
    d.derivatives().resize(p);
    for (int l = 0; l < p; ++l) {
      d.derivatives()(l) = Inner(l == k ? 1.0 : 0.0, Eigen::VectorXd::Zero(p));
    }
  }
  Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> h(hessian, p,
                                                                                       p);
  h.setZero();
  const bool log_y = model == kNelson;
  for (int i = 0; i < residual_count(); ++i) {
    const double xs[2] = {dataset_.x(i, 0), model == kNelson ? dataset_.x(i, 1) : 0.0};
    const double y = log_y ? std::log(dataset_.y(i)) : dataset_.y(i);
    const Outer f = Evaluate<Outer>(model, duals.data(), xs);
    const double r = y - f.value().value();
    // r = y − f: ∇r = −∇f, ∇²r = −∇²f; ∇²(½ r²) = ∇r ∇rᵀ + r ∇²r.
    for (int k = 0; k < p; ++k) {
      const Inner& df_k = f.derivatives()(k);
      for (int l = 0; l <= k; ++l) {
        const double second = df_k.derivatives().size() ? df_k.derivatives()(l) : 0.0;
        h(k, l) += f.value().derivatives()(k) * f.value().derivatives()(l) - r * second;
      }
    }
    if (!std::isfinite(r)) return false;
  }
  for (int k = 0; k < p; ++k) {
    for (int l = 0; l < k; ++l) h(l, k) = h(k, l);
  }
  h *= objective_factor;
  return h.allFinite();
}

}  // namespace suspopt
