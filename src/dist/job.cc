#include "dist/job.h"

#include "dist/bytes.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/config.h"

#ifdef SWARMNAV_WITH_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only (the deprecated C++ bindings need libmpi_cxx)
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace swarmnav::dist {
namespace {

int g_rank = 0, g_size = 1;

#ifdef SWARMNAV_WITH_MPI
bool g_started = false;

void Check(int rc, const char* what) {
  if (rc != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + what + " failed");
}
#endif

}  // namespace

void Init(int* argc, char*** argv) {
#ifdef SWARMNAV_WITH_MPI
  if (g_started || (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK"))) return;
  Check(MPI_Init(argc, argv), "MPI_Init");
  MPI_Comm_rank(MPI_COMM_WORLD, &g_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &g_size);
  g_started = true;
  if (g_rank != 0 && !std::freopen("/dev/null", "w", stdout)) std::fclose(stdout);
#else
  (void)argc;
  (void)argv;
#endif
}

void Finalize() {
#ifdef SWARMNAV_WITH_MPI
  if (g_started) MPI_Finalize();
  g_started = false;
#endif
}

void Abort(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
#ifdef SWARMNAV_WITH_MPI
  if (g_started && g_size > 1) MPI_Abort(MPI_COMM_WORLD, code);
  if (g_started) MPI_Finalize();
#endif
  std::exit(code);
}

std::vector<size_t> MyShare(size_t n) {
  std::vector<size_t> mine;
  for (size_t i = static_cast<size_t>(g_rank); i < n; i += static_cast<size_t>(g_size)) mine.push_back(i);
  return mine;
}

int Rank() { return g_rank; }
int Size() { return g_size; }
bool Active() { return g_size > 1; }

std::vector<std::string> AllGather(const std::string& bytes) {
  if (!Active()) return {bytes};
#ifdef SWARMNAV_WITH_MPI
  int mine = static_cast<int>(bytes.size());
  if (bytes.size() > static_cast<size_t>(INT32_MAX)) throw std::runtime_error("MPI: message over 2 GiB");
  std::vector<int> sizes(g_size), offsets(g_size);
  Check(MPI_Allgather(&mine, 1, MPI_INT, sizes.data(), 1, MPI_INT, MPI_COMM_WORLD), "MPI_Allgather");
  long long total = 0;
  for (int r = 0; r < g_size; ++r) {
    offsets[r] = static_cast<int>(total);
    total += sizes[r];
  }
  if (total > INT32_MAX) throw std::runtime_error("MPI: gathered results over 2 GiB");
  std::string all(static_cast<size_t>(total), '\0');
  Check(MPI_Allgatherv(bytes.data(), mine, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, MPI_COMM_WORLD),
        "MPI_Allgatherv");
  std::vector<std::string> out(g_size);
  for (int r = 0; r < g_size; ++r) out[r] = all.substr(offsets[r], sizes[r]);
  return out;
#else
  return {bytes};
#endif
}

std::string Broadcast(const std::string& bytes) {
  if (!Active()) return bytes;
#ifdef SWARMNAV_WITH_MPI
  long long n = static_cast<long long>(bytes.size());
  Check(MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, MPI_COMM_WORLD), "MPI_Bcast");
  if (n > INT32_MAX) throw std::runtime_error("MPI: broadcast over 2 GiB");
  std::string out = g_rank == 0 ? bytes : std::string(static_cast<size_t>(n), '\0');
  Check(MPI_Bcast(out.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD), "MPI_Bcast");
  return out;
#else
  return bytes;
#endif
}

#ifdef SWARMNAV_WITH_MPI
namespace {
template <typename T>
void ReduceThenBroadcast(T* data, size_t n, MPI_Datatype type, MPI_Op op) {
  if (n > static_cast<size_t>(INT32_MAX)) throw std::runtime_error("MPI: reduction over 2^31 values");
  std::vector<T> sum(g_rank == 0 ? n : 0);
  Check(MPI_Reduce(data, g_rank == 0 ? sum.data() : nullptr, static_cast<int>(n), type, op, 0, MPI_COMM_WORLD),
        "MPI_Reduce");
  if (g_rank == 0) std::copy(sum.begin(), sum.end(), data);
  Check(MPI_Bcast(data, static_cast<int>(n), type, 0, MPI_COMM_WORLD), "MPI_Bcast");
}
}  // namespace
#endif

void SumToAll(float* data, size_t n) {
#ifdef SWARMNAV_WITH_MPI
  if (Active()) ReduceThenBroadcast(data, n, MPI_FLOAT, MPI_SUM);
#else
  (void)data;
  (void)n;
#endif
}

void SumToAll(double* data, size_t n) {
#ifdef SWARMNAV_WITH_MPI
  if (Active()) ReduceThenBroadcast(data, n, MPI_DOUBLE, MPI_SUM);
#else
  (void)data;
  (void)n;
#endif
}

long long SumToAll(long long v) {
#ifdef SWARMNAV_WITH_MPI
  if (Active()) ReduceThenBroadcast(&v, 1, MPI_LONG_LONG, MPI_SUM);
#endif
  return v;
}

double SumToAll(double v) {
  SumToAll(&v, 1);
  return v;
}

long long MinToAll(long long v) {
#ifdef SWARMNAV_WITH_MPI
  if (Active()) ReduceThenBroadcast(&v, 1, MPI_LONG_LONG, MPI_MIN);
#endif
  return v;
}

void Barrier() {
#ifdef SWARMNAV_WITH_MPI
  if (Active()) Check(MPI_Barrier(MPI_COMM_WORLD), "MPI_Barrier");
#endif
}

void RequireSame(const std::string& value, const std::string& what) {
  if (!Active()) return;
  const std::string root = Broadcast(value);
  const int differs = root != value;
  long long any = SumToAll(static_cast<long long>(differs));
  if (differs) throw InputError("rank " + std::to_string(g_rank) + " of " + std::to_string(g_size) + ": " + what +
                                " differs from rank 0's (every rank must run the same command on the same files)");
  if (any) throw InputError(what + " differs between ranks (see the other ranks' messages)");
}

}  // namespace swarmnav::dist
