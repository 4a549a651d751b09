// A study spread over the processes of an MPI job: `mpirun -np N suspopt bench ...`.
#pragma once

#include <string>
#include <vector>

namespace suspopt::cli {

// This process's place in its MPI job. Outside mpirun (no launcher in the environment) it is the
// only process (rank 0 of 1) and MPI is never initialised. Under mpirun, MPI is initialised here
// and finalised by the destructor. Throws UsageError when started by mpirun with more than one
// process but built without MPI (each process would run the whole study).
class MpiJob {
 public:
  MpiJob();
  ~MpiJob();
  MpiJob(const MpiJob&) = delete;
  MpiJob& operator=(const MpiJob&) = delete;

  int rank() const { return rank_; }
  int ranks() const { return ranks_; }

  // Every process's `text`, in rank order, on rank 0 (empty elsewhere). Collective.
  std::vector<std::string> GatherOnRoot(const std::string& text) const;
  // Rank 0's `value` on every process. Collective.
  int BroadcastFromRoot(int value) const;

  // Whether this suspopt was built with MPI.
  static bool available();

 private:
  int rank_ = 0;
  int ranks_ = 1;
  bool initialised_ = false;
};

}  // namespace suspopt::cli
