// Reads the parameters of a checkpoint written by torch::save(module) without libtorch, so that every
// process that only runs a policy (eval, rollout, render, the plugin library) starts without it.
//
// The file is a zip archive of stored entries: <dir>/data.pkl, a pickle (protocol 2) of the module tree
// whose tensors are persistent references to raw little-endian storages <dir>/data/<key>. This reader
// runs the subset of the pickle machine that torch::save writes (the opcodes of a module tree of float
// tensors) and refuses everything else by name: other opcodes, callables, storage types or devices,
// compressed entries, tensors that reach past their storage.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace swarmnav {

struct ArchiveTensor {
  std::vector<int64_t> shape;
  std::vector<float> values;  // row-major (the tensor's strides applied)
};

// Every tensor of the module tree by its dotted name ("gru.weight_ih_l0", "a1.bias", ...). Throws
// std::runtime_error saying what is wrong (the caller names the file).
std::map<std::string, ArchiveTensor> ReadTorchArchive(const std::string& path);

}  // namespace swarmnav
