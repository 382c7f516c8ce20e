// The OpenMPI implementation of dist::Backend, built as the loadable module libswarmnav_dist_mpi.so.
#include "dist/backend.h"

#include <algorithm>
#include <climits>
#include <cstdint>
#include <stdexcept>

#define OMPI_SKIP_MPICXX 1  // the C API only (the deprecated C++ bindings need libmpi_cxx)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

namespace swarmnav::dist {
namespace {

void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}

class MpiBackend final : public Backend {
 public:
  void Init(int* argc, char*** argv, int* rank, int* size) override {
    Check(MPI_Init(argc, argv), "MPI_Init");
    started_ = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
    *rank = rank_;
    *size = size_;
  }
  void Finalize() override {
    if (started_) MPI_Finalize();
    started_ = false;
  }
  void Abort(int code) override {
    if (started_ && size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
    Finalize();
  }
  std::vector<std::string> AllGather(const std::string& bytes) override {
    if (bytes.size() > static_cast<size_t>(INT32_MAX)) throw std::runtime_error("MPI: message over 2 GiB");
    int mine = static_cast<int>(bytes.size());
    std::vector<int> sizes(size_), offsets(size_);
    Check(MPI_Allgather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
    long long total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = static_cast<int>(total);
      total += sizes[r];
    }
    if (total > INT32_MAX) throw std::runtime_error("MPI: gathered results over 2 GiB");
    std::string all(static_cast<size_t>(total), '\0');
    Check(MPI_Allgatherv(bytes.data(), mine, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR,
                         MPI_COMM_WORLD),
          "MPI_Allgatherv");
    std::vector<std::string> out(size_);
    for (int r = 0; r < size_; ++r) out[r] = all.substr(offsets[r], sizes[r]);
    return out;
  }
  std::string Broadcast(const std::string& bytes) override {
    long long n = static_cast<long long>(bytes.size());
    Check(MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
    if (n > INT32_MAX) throw std::runtime_error("MPI: broadcast over 2 GiB");
    std::string out = rank_ == 0 ? bytes : std::string(static_cast<size_t>(n), '\0');
    Check(MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return out;
  }
  void SumToAll(float* data, size_t n) override { ReduceThenBroadcast(data, n, MPI_FLOAT, MPI_SUM); }
  void SumToAll(double* data, size_t n) override { ReduceThenBroadcast(data, n, MPI_DOUBLE, MPI_SUM); }
  void SumToAll(long long* data, size_t n) override { ReduceThenBroadcast(data, n, MPI_LONG_LONG, MPI_SUM); }
  void MinToAll(long long* data, size_t n) override { ReduceThenBroadcast(data, n, MPI_LONG_LONG, MPI_MIN); }
  void Barrier() override { Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier"); }

 private:
  template <typename T>
  void ReduceThenBroadcast(T* data, size_t n, MPI_Datatype type, MPI_Op op) {
    if (n > static_cast<size_t>(INT32_MAX)) throw std::runtime_error("MPI: reduction over 2^31 values");
    std::vector<T> sum(rank_ == 0 ? n : 0);
    Check(MPI_Reduce(data, rank_ == 0 ? sum.data() : nullptr, static_cast<int>(n), type, op, 0, MPI_COMM_WORLD),
          "MPI_Reduce");
    if (rank_ == 0) std::copy(sum.begin(), sum.end(), data);
    Check(MPI_Bcast(data, static_cast<int>(n), type, 0, MPI_COMM_WORLD), "MPI_Bcast");
  }

  bool started_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace
}  // namespace swarmnav::dist

extern "C" swarmnav::dist::Backend* swarmnav_dist_mpi_backend() { return new swarmnav::dist::MpiBackend(); }
