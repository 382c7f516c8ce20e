// The seam between the job (job.cc, always linked, no MPI) and the MPI implementation
// (mpi_backend.cc, the loadable module libswarmnav_dist_mpi.so, loaded only under mpirun). A process
// that was not launched by mpirun never loads libmpi: the plugin library, rollouts and plain CLI runs
// start without it.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace swarmnav::dist {

class Backend {
 public:
  virtual ~Backend() = default;
  // Starts MPI; sets this process's rank and the job's size.
  virtual void Init(int* argc, char*** argv, int* rank, int* size) = 0;
  virtual void Finalize() = 0;
  virtual void Abort(int code) = 0;  // MPI_Abort of the whole job
  virtual std::vector<std::string> AllGather(const std::string& bytes) = 0;
  virtual std::string Broadcast(const std::string& bytes) = 0;
  // Reduce on rank 0, then broadcast: every rank gets the same bits.
  virtual void SumToAll(float* data, size_t n) = 0;
  virtual void SumToAll(double* data, size_t n) = 0;
  virtual void SumToAll(long long* data, size_t n) = 0;
  virtual void MinToAll(long long* data, size_t n) = 0;
  virtual void Barrier() = 0;
};

}  // namespace swarmnav::dist

// The module's one exported symbol: a new backend (owned by the caller).
extern "C" swarmnav::dist::Backend* swarmnav_dist_mpi_backend();
