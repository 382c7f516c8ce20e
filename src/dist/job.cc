#include "dist/job.h"

#include "dist/backend.h"
#include "dist/bytes.h"

#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

#include "core/config.h"
#include "core/module_path.h"

namespace swarmnav::dist {
namespace {

int g_rank = 0, g_size = 1;
std::unique_ptr<Backend> g_backend;  // set only under mpirun (the MPI module loaded)

constexpr const char* kModule = "libswarmnav_dist_mpi.so";

// The MPI module: $SWARMNAV_DIST_MPI, else beside the binary that holds this code (core/module_path.h).
std::unique_ptr<Backend> LoadBackend() {
  std::string tried;
  const std::string path = FindModule(kModule, "SWARMNAV_DIST_MPI", reinterpret_cast<void*>(&LoadBackend), tried);
  if (!path.empty()) {
    // RTLD_GLOBAL: OpenMPI's own components, which it dlopens, resolve their symbols in libmpi.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) throw InputError(path + ": cannot load the MPI module: " + dlerror());
    auto make = reinterpret_cast<Backend* (*)()>(dlsym(handle, "swarmnav_dist_mpi_backend"));
    if (!make) throw InputError(path + ": not a SwarmNav MPI module (no swarmnav_dist_mpi_backend)");
    return std::unique_ptr<Backend>(make());
  }
#ifdef SWARMNAV_WITH_MPI
  throw InputError("launched by mpirun, but the MPI module " + std::string(kModule) + " is not there (looked for " +
                   tried + "; SWARMNAV_DIST_MPI names it)");
#else
  return nullptr;  // built without MPI: every rank runs as a job of one process, as before
#endif
}

}  // namespace

void Init(int* argc, char*** argv) {
  if (g_backend || (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK"))) return;
  try {
    g_backend = LoadBackend();
  } catch (const InputError& e) {
    std::fprintf(stderr, "swarmnav: %s\n", e.what());
    std::exit(2);
  }
  if (!g_backend) return;
  g_backend->Init(argc, argv, &g_rank, &g_size);
  if (g_rank != 0 && !std::freopen("/dev/null", "w", stdout)) std::fclose(stdout);
}

void Finalize() {
  if (g_backend) g_backend->Finalize();
}

void Abort(int code) {
  std::fflush(stdout);
  std::fflush(stderr);
  if (g_backend) g_backend->Abort(code);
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
  return g_backend->AllGather(bytes);
}

std::string Broadcast(const std::string& bytes) {
  if (!Active()) return bytes;
  return g_backend->Broadcast(bytes);
}

void SumToAll(float* data, size_t n) {
  if (Active()) g_backend->SumToAll(data, n);
}

void SumToAll(double* data, size_t n) {
  if (Active()) g_backend->SumToAll(data, n);
}

long long SumToAll(long long v) {
  if (Active()) g_backend->SumToAll(&v, 1);
  return v;
}

double SumToAll(double v) {
  SumToAll(&v, 1);
  return v;
}

long long MinToAll(long long v) {
  if (Active()) g_backend->MinToAll(&v, 1);
  return v;
}

void Barrier() {
  if (Active()) g_backend->Barrier();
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
