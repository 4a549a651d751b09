#include "apps/mpi_job.h"

#include <cstdlib>
#include <string>

#include "core/common/error.h"

#ifdef SUSPOPT_WITH_MPI
// Every call goes to MPI's profiling names (PMPI_*): the sequential MUMPS under Ipopt exports
// dummy MPI_Init, MPI_Comm_rank and MPI_Finalize, which the dynamic linker may bind first.
#include <mpi.h>
#endif

namespace suspopt::cli {
namespace {

// The job size the launcher announces (Open MPI, PMI and PMIx launchers, Slurm's srun); 1 when
// not started by one.
int LaunchedSize() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "SLURM_NTASKS"}) {
    if (const char* value = std::getenv(name); value != nullptr) {
      const int size = std::atoi(value);
      if (size > 0) return size;
    }
  }
  return 1;
}

}  // namespace

bool MpiJob::available() {
#ifdef SUSPOPT_WITH_MPI
  return true;
#else
  return false;
#endif
}

MpiJob::MpiJob() {
  const int launched = LaunchedSize();
  if (launched <= 1) return;
#ifdef SUSPOPT_WITH_MPI
  int already = 0;
  PMPI_Initialized(&already);
  if (!already) {
    PMPI_Init(nullptr, nullptr);
    initialised_ = true;
  }
  PMPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  PMPI_Comm_size(MPI_COMM_WORLD, &ranks_);
#else
  throw UsageError("started by an MPI launcher with " + std::to_string(launched) +
                   " processes, but this suspopt was built without MPI (install libopenmpi-dev "
                   "and rebuild)");
#endif
}

MpiJob::~MpiJob() {
#ifdef SUSPOPT_WITH_MPI
  if (initialised_) PMPI_Finalize();
#endif
}

std::vector<std::string> MpiJob::GatherOnRoot(const std::string& text) const {
  if (ranks_ == 1) return {text};
#ifdef SUSPOPT_WITH_MPI
  const int length = static_cast<int>(text.size());
  std::vector<int> lengths(static_cast<std::size_t>(ranks_));
  PMPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<std::size_t>(ranks_), 0);
  std::string all;
  if (rank_ == 0) {
    long total = 0;
    for (int r = 0; r < ranks_; ++r) {
      offsets[static_cast<std::size_t>(r)] = static_cast<int>(total);
      total += lengths[static_cast<std::size_t>(r)];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  PMPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR,
               0, MPI_COMM_WORLD);
  std::vector<std::string> texts;
  if (rank_ == 0) {
    for (int r = 0; r < ranks_; ++r) {
      texts.push_back(all.substr(static_cast<std::size_t>(offsets[static_cast<std::size_t>(r)]),
                                 static_cast<std::size_t>(lengths[static_cast<std::size_t>(r)])));
    }
  }
  return texts;
#else
  return {text};
#endif
}

int MpiJob::BroadcastFromRoot(int value) const {
#ifdef SUSPOPT_WITH_MPI
  if (ranks_ > 1) PMPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
#endif
  return value;
}

}  // namespace suspopt::cli
