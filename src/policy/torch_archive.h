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

// A module tree pickled by Python's torch.save(module) (torch >= 1.6 zip format): what
// `swarmnav import-rl-rvo` needs from RL-RVO's authors' checkpoint. Python modules pickle their
// attributes as `_parameters` / `_buffers` / `_modules` dicts; tensors are rebuilt through
// torch._utils._rebuild_tensor_v2 / _rebuild_parameter from float32 storages (cpu or cuda: the stored
// bytes are the same). No Python class is run: a class is recorded by name only.
struct PythonModuleArchive {
  std::map<std::string, ArchiveTensor> tensors;  // "pi.net_out.0.weight", ... (parameters and buffers)
  std::map<std::string, std::string> classes;    // "" -> the root's class, "pi" -> "module.GaussianActor", ...
  // Plain attributes (str, int, float, bool) of every module, as text: "pi.rnn_reader.mode" -> "biGRU".
  std::map<std::string, std::string> attributes;
};
PythonModuleArchive ReadPythonModuleArchive(const std::string& path);

}  // namespace swarmnav
