// A curve fit whose data come at run time: the residuals' count is kDynamic (as Ceres' DYNAMIC),
// the Jacobian automatic, and Ceres and Ipopt solve it through the solver registry
// (docs/library.md "A problem of your own").
//   autodiff_fit [POINTS]
#include <suspopt/core/opt/autodiff_problem.h>
#include <suspopt/solvers/solver_registry.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

// y = a exp(−b t) through the points (t, y): least squares over (a, b).
struct Decay {
  static constexpr int kParameters = 2;
  static constexpr int kResiduals = suspopt::kDynamic;
  std::vector<double> t, y;
  int residual_count() const { return static_cast<int>(t.size()); }
  template <class T>
  bool operator()(const T* p, T* r) const {
    using std::exp;
    for (std::size_t k = 0; k < t.size(); ++k) r[k] = p[0] * exp(-p[1] * t[k]) - y[k];
    return true;
  }
};

int main(int argc, char** argv) {
  Decay data;
  for (int k = 0; k < (argc > 1 ? std::stoi(argv[1]) : 50); ++k) {
    data.t.push_back(0.1 * k);
    data.y.push_back(2.0 * std::exp(-0.05 * k) + 0.01 * std::sin(k));  // a = 2, b = 0.5, noise
  }
  const suspopt::AutoDiffProblem<Decay> fit("decay", Eigen::Vector2d(1.0, 1.0), data);
  for (const char* name : {"ceres", "ipopt"}) {
    const suspopt::SolverSummary s = suspopt::MakeSolver(name)->Solve(fit);
    std::printf("%s: a = %.4f, b = %.4f\n", s.BriefReport().c_str(), s.parameters[0],
                s.parameters[1]);
  }
}
