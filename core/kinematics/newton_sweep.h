// Kinematic analysis by Newton–Kantorovich over the wheel travel (paper, eq. 23–25).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "core/kinematics/carrier_pose.h"
#include "core/kinematics/mechanism.h"
#include "core/kinematics/travel_grid.h"

namespace suspopt {

// The first guess at each position of a sweep.
enum class Predictor {
  kPrevious,   // the paper: each position starts from the previous one
  kSecant,     // linear extrapolation from the two previous positions
  kQuadratic,  // quadratic extrapolation from the three previous positions
  kCubic,      // cubic extrapolation from the four previous positions
};
// Near design, where fewer previous positions exist, the predictors fall back to lower orders.

// The predictor's name as the command line and the docs spell it ("previous", "secant",
// "quadratic", "cubic"), and back; nullopt for any other name.
std::string ToString(Predictor predictor);
std::optional<Predictor> ParsePredictor(const std::string& name);
std::vector<std::string> PredictorNames();

struct NewtonOptions {
  // Converged when both the largest update and the largest residual (a length error) are below it.
  double tolerance_mm = 1e-10;
  int max_iterations = 20;
  // An update larger than this means Newton left the assembly branch.
  double max_step_mm = 100.0;
  // A Jacobian whose LU pivots span more than this ratio is singular (toggle or lock-up).
  double singular_pivot_ratio = 1e-12;
  // After an update smaller than this the Jacobian is not factorised again: it has changed by a
  // relative ~1e-9, which perturbs the next (already ~1e-12 mm) update far below rounding.
  double refactor_above_mm = 1e-6;
  Predictor predictor = Predictor::kCubic;
};

enum class PositionStatus {
  kConverged,
  kMaxIterations,     // no convergence: typically the mechanism cannot assemble there
  kSingularJacobian,  // a toggle or lock-up position
  kStepTooLarge,      // Newton diverged away from the branch
  kNonFinite,         // NaN or infinity appeared
  kBranchChange,      // the Jacobian's determinant changed sign: a toggle lies in between
  kRockerDeadPoint,   // the carrier is placed, but a rocker's rod fell in line with its arm
};

std::string ToString(PositionStatus status);

struct PositionSolution {
  PositionStatus status = PositionStatus::kConverged;
  int iterations = 0;            // Newton updates taken
  int factorizations = 0;        // LU factorisations of the Jacobian
  double max_residual_mm = 0.0;  // at the returned pose
  double last_step_mm = 0.0;
  double pivot_ratio = 1.0;  // min/max |pivot| of the last LU, a cheap conditioning measure
  int determinant_sign = 0;  // sign of det(∂F/∂x) at the last factorisation
  int rocker = -1;           // with kRockerDeadPoint: the rocker's index in Mechanism::rockers()
};

// The derivatives of a solved pose with respect to the inputs, from the implicit function theorem
// (∂F/∂x ẋ = −∂F/∂input; ∂F/∂x ẍ = −D²F[ṗ, ṗ] for the second order along the travel).
struct PoseDerivatives {
  CarrierPose velocity;      // d pose / d travel (mm per mm; gs.z() is 1)
  CarrierPose acceleration;  // d² pose / d travel² (per mm; gs.z() is 0)
  // d pose / d (value of driver k) at fixed travel, for each of Mechanism::drivers() (the rest
  // zero).
  std::array<CarrierPose, kMaxDrivers> driver_velocity = {};
};

// Solves the eight equations for the pose with Z_Gs = `z_gs` and the drivers at `inputs`, starting
// from `*pose` (its gs.z() is overwritten). On return `*pose` holds the last iterate; it is a
// solution only when the status is kConverged. Allocates nothing.
// With `derivatives`, a converged solve also returns the pose's derivatives from one fresh
// factorisation of the exact Jacobian at the solution (measured cheaper than refining the solves
// of Newton's older factorisation).
PositionSolution SolvePosition(const Mechanism& mechanism, double z_gs,
                               const NewtonOptions& options, CarrierPose* pose,
                               PoseDerivatives* derivatives = nullptr,
                               const DriverValues& inputs = {});

// The pose velocity at a solved `pose`: d pose / d travel (mm per mm; gs.z() is 1), the tangent
// −(∂F/∂x)⁻¹ ∂F/∂z of the implicit function theorem, from one exact Jacobian and LU factorisation
// at `pose` itself. Allocates nothing.
CarrierPose PoseVelocity(const Mechanism& mechanism, const CarrierPose& pose,
                         const DriverValues& inputs = {});
// All derivatives at a solved `pose`, from one fresh factorisation (what the sweep stores).
PoseDerivatives ComputePoseDerivatives(const Mechanism& mechanism, const CarrierPose& pose,
                                       const DriverValues& inputs = {});

// How the sweep ended in one direction (bump or rebound) from design.
struct SweepEnd {
  bool complete = true;
  double last_good_travel_mm = 0.0;
  double failed_travel_mm = 0.0;  // meaningful when !complete
  std::size_t failed_index = 0;   // the grid's position that failed, when !complete
  PositionSolution failure;       // the failed solve, when !complete

  // The failed solve in words: its status, then the rocker (a dead point) or the residual,
  // iterations and pivot ratio.
  std::string Failure() const;
};

// Which input a sweep varies; the others stay at SweepData's fixed values.
enum class SweepInput {
  kTravel,  // the wheel travel (the paper's sweep), the drivers at `inputs`
  kDriver,  // driver `driver` (a steering rack), at travel_mm, the other drivers at `inputs`
  kPath,    // travel and drivers together: position i at path_travel[i] and path_inputs[i] (an
            // axle's bump, roll and steer sweeps; grid.travel is then the path's parameter)
};

// Per-sweep workspace and results (Pinocchio's Data): allocated once for a grid, reused by every
// RunSweep on it. Position i of the grid is solved when first_solved ≤ i ≤ last_solved.
struct SweepData {
  // `with_velocities`: RunSweep also stores each solved position's PoseDerivatives (from Newton's
  // factorisation), which the rate and first-order channels (camber gain, roll centre, ...) read.
  explicit SweepData(TravelGrid grid, bool with_velocities = false);

  TravelGrid grid;  // values of the swept input, mm; design_index is where it is 0
  SweepInput input = SweepInput::kTravel;
  // The swept driver of a kDriver sweep (Mechanism::drivers()); RunSweep throws
  // std::out_of_range for a kDriver sweep without one.
  int driver = -1;
  double travel_mm = 0.0;  // the fixed travel of a driver sweep
  DriverValues inputs;     // the fixed driver values (none given: all at 0)
  // A kPath sweep's inputs, one per grid position (the design position's at 0): set both, of the
  // grid's size, before RunSweep, which throws std::invalid_argument otherwise.
  std::vector<double> path_travel;
  std::vector<DriverValues> path_inputs;
  // Optionally, a kPath sweep's first guess at each position (a pose solved there before, as an
  // axle's roll in degrees has): used instead of the predictor when it holds one per position.
  std::vector<CarrierPose> path_guesses;
  // The first guess at grid.design_index; the design pose when empty (enough at rack 0).
  std::optional<CarrierPose> start;
  bool with_velocities = false;
  std::vector<CarrierPose> poses;
  std::vector<PoseDerivatives> derivatives;  // empty unless with_velocities
  std::vector<int> iterations;
  std::vector<int> factorizations;
  std::vector<double> max_residual_mm;
  std::size_t first_solved = 0;
  std::size_t last_solved = 0;
  bool design_solved = false;
  SweepEnd bump;     // towards larger values of the input
  SweepEnd rebound;  // towards smaller values

  bool complete() const { return bump.complete && rebound.complete; }
  std::size_t solved_count() const { return last_solved - first_solved + 1; }
  // The inputs at position i.
  double TravelAt(std::size_t i) const {
    if (input == SweepInput::kPath) return path_travel[i];
    return input == SweepInput::kTravel ? grid.travel[i] : travel_mm;
  }
  DriverValues InputsAt(std::size_t i) const {
    if (input == SweepInput::kPath) return path_inputs[i];
    DriverValues values = inputs;
    if (input == SweepInput::kDriver) {
      values.Set(driver, grid.travel[i]);
    }
    return values;
  }
  // One line for a user: the reached range and why each incomplete direction stopped.
  std::string Describe() const;
};

// Sweeps the input from its zero outward, up first, then down; every position starts from the
// predictor's guess, and a converged carrier is checked for its rockers' dead points
// (kRockerDeadPoint; each rocker's angle then follows in closed form, RockerAngleAt). A position
// that fails ends its direction (recorded in data.bump/rebound); the
// design position itself failing (a singular design) ends both. Allocates nothing.
void RunSweep(const Mechanism& mechanism, const NewtonOptions& options, SweepData& data);

}  // namespace suspopt
