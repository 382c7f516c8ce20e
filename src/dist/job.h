// The MPI job this process is part of (OpenMPI, the way OpenAI Baselines ran PPO), or a job of one
// process. Plain `swarmnav ...` never touches MPI; under `mpirun -np K swarmnav ...` every rank runs the
// same command, work is split by a deterministic schedule (trials, runs, environments), and rank 0
// gathers, writes the files and prints the summary.
//
// The job is process-wide by nature (MPI_COMM_WORLD): these functions are the one place that knows it.
// Built without MPI (SWARMNAV_WITH_MPI off), every function acts as for a job of one process.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace swarmnav::dist {

// Starts MPI when this process was launched by mpirun (OpenMPI's OMPI_COMM_WORLD_SIZE or PMIx's
// PMIX_RANK in the environment); otherwise does nothing. On ranks other than 0, stdout goes to
// /dev/null (the summary is rank 0's). Call once, first thing in main.
void Init(int* argc, char*** argv);
// Ends MPI (a no-op when it was not started). Call at a normal exit.
void Finalize();
// Ends the whole job with `code` (MPI_Abort): a rank that fails must not leave the others waiting in
// a collective. Outside a job of several processes: std::exit(code).
[[noreturn]] void Abort(int code);

int Rank();     // 0 outside MPI
int Size();     // 1 outside MPI
inline bool IsRoot() { return Rank() == 0; }
bool Active();  // Size() > 1

// Collectives. Every rank must call them in the same order with the same sizes.
std::vector<std::string> AllGather(const std::string& bytes);  // every rank's bytes, by rank
std::string Broadcast(const std::string& bytes);               // rank 0's bytes, on every rank
// Sums `data` over the ranks on rank 0 and broadcasts the sum: the same bits on every rank (an
// allreduce is not bound to give every rank identical floating-point results).
void SumToAll(float* data, size_t n);
void SumToAll(double* data, size_t n);
long long SumToAll(long long v);
double SumToAll(double v);
long long MinToAll(long long v);
void Barrier();

// Refuses (InputError) when the ranks disagree on `what` (e.g. the command line or a config file's
// content hash): rank 0 broadcasts its value, the others compare.
void RequireSame(const std::string& value, const std::string& what);

}  // namespace swarmnav::dist
