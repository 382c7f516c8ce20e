#include "policy/torch_archive.h"

#include "core/file_hash.h"
#include "core/input_file.h"

#include <bit>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <stdexcept>

namespace swarmnav {
namespace {

static_assert(std::endian::native == std::endian::little, "the storages are little-endian floats");

using Error = std::runtime_error;

uint32_t U32(const std::string& b, size_t at) {
  if (at + 4 > b.size()) throw Error("zip: a record reaches past the end of the file");
  uint32_t v;
  std::memcpy(&v, b.data() + at, 4);
  return v;
}
uint16_t U16(const std::string& b, size_t at) {
  if (at + 2 > b.size()) throw Error("zip: a record reaches past the end of the file");
  uint16_t v;
  std::memcpy(&v, b.data() + at, 2);
  return v;
}

struct ZipEntry {
  size_t data = 0, size = 0;
  uint32_t crc32 = 0;  // the central directory's check value of the entry's bytes
  bool stored = true;  // not compressed (torch::save stores the pickle and the storages; its code is deflated)
};

// The entries of a zip archive by name.
std::map<std::string, ZipEntry> ZipEntries(const std::string& b) {
  // The end-of-central-directory record: 22 bytes plus a comment of at most 65535.
  if (b.size() < 22) throw Error("not a zip archive (shorter than its end record)");
  size_t eocd = std::string::npos;
  const size_t lowest = b.size() > 22 + 65535 ? b.size() - 22 - 65535 : 0;
  for (size_t i = b.size() - 21; i-- > lowest;)
    if (U32(b, i) == 0x06054b50) {
      eocd = i;
      break;
    }
  if (eocd == std::string::npos) throw Error("not a zip archive (no end-of-central-directory record)");
  const uint16_t count = U16(b, eocd + 10);
  const uint32_t cd_size = U32(b, eocd + 12), cd_offset = U32(b, eocd + 16);
  if (count == 0xFFFF || cd_size == 0xFFFFFFFF || cd_offset == 0xFFFFFFFF)
    throw Error("zip: a zip64 archive (over 4 GiB or 65535 entries) is not supported");
  std::map<std::string, ZipEntry> out;
  size_t at = cd_offset;
  for (int k = 0; k < count; ++k) {
    if (U32(b, at) != 0x02014b50) throw Error("zip: damaged central directory");
    const uint16_t method = U16(b, at + 10);
    const uint32_t crc = U32(b, at + 16), packed = U32(b, at + 20), size = U32(b, at + 24);
    const uint16_t name_len = U16(b, at + 28), extra_len = U16(b, at + 30), comment_len = U16(b, at + 32);
    const uint32_t local = U32(b, at + 42);
    if (at + 46 + name_len > b.size()) throw Error("zip: damaged central directory");
    const std::string name = b.substr(at + 46, name_len);
    if (packed == 0xFFFFFFFF || size == 0xFFFFFFFF || local == 0xFFFFFFFF)
      throw Error("zip: entry " + name + " needs zip64, not supported");
    if (U32(b, local) != 0x04034b50) throw Error("zip: damaged local header of " + name);
    const size_t data = static_cast<size_t>(local) + 30 + U16(b, local + 26) + U16(b, local + 28);
    if (data + packed > b.size()) throw Error("zip: entry " + name + " reaches past the end of the file");
    out[name] = {data, size, crc, method == 0 && packed == size};
    at += 46 + name_len + extra_len + comment_len;
  }
  return out;
}

// A value of the pickle machine.
struct Py;
using PyPtr = std::shared_ptr<Py>;
struct Py {
  enum class Kind { kNone, kBool, kInt, kFloat, kStr, kTuple, kList, kDict, kGlobal, kObject, kStorage, kTensor };
  Kind kind = Kind::kNone;
  int64_t i = 0;
  double f = 0.0;
  std::string s;                                 // str; global "module.name"; object class; storage key
  std::string type;                              // storage: its class ("torch.FloatStorage")
  std::vector<PyPtr> items;                      // tuple, list
  std::vector<std::pair<PyPtr, PyPtr>> entries;  // dict; object state
  PyPtr storage;                                 // tensor
  std::vector<int64_t> shape, stride;            // tensor
};

PyPtr Make(Py::Kind kind) {
  auto p = std::make_shared<Py>();
  p->kind = kind;
  return p;
}

std::vector<int64_t> Ints(const PyPtr& t, const char* what) {
  if (!t || t->kind != Py::Kind::kTuple) throw Error(std::string("pickle: a tensor's ") + what + " is not a tuple");
  std::vector<int64_t> out;
  for (const PyPtr& v : t->items) {
    if (v->kind != Py::Kind::kInt) throw Error(std::string("pickle: a tensor's ") + what + " holds a non-integer");
    out.push_back(v->i);
  }
  return out;
}

// The pickle machine (protocol 2, the opcodes torch::save writes): its stack, marks and memo over the
// bytes of one pickle, each group of opcodes in its own step. `python`: a pickle of Python's
// torch.save(module), which also rebuilds parameters (_rebuild_parameter), builds empty sets (a
// module's _non_persistent_buffers_set) and names cuda storages.
class Unpickler {
 public:
  Unpickler(const std::string& bytes, bool python) : b_(bytes), python_(python) {}

  // Runs the pickle to its STOP and returns its result.
  PyPtr Run() {
    while (true) {
      const uint8_t op = Byte();
      if (op == 0x80) {  // PROTO
        Byte();
        continue;
      }
      if (op == '.') return Pop();  // STOP
      if (op == '(') {              // MARK
        marks_.push_back(stack_.size());
        continue;
      }
      if (Scalar(op) || Memo(op) || Container(op) || Object(op)) continue;
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", op);
      throw Error(std::string("pickle: unsupported opcode ") + hex + " at byte " + std::to_string(at_ - 1));
    }
  }

 private:
  // ---- the opcodes' arguments ----
  void Need(size_t n) const {
    if (at_ + n > b_.size()) throw Error("pickle: truncated");
  }
  uint8_t Byte() {
    Need(1);
    return static_cast<uint8_t>(b_[at_++]);
  }
  std::string Line() {  // up to the next newline (GLOBAL's module and name)
    const size_t end = b_.find('\n', at_);
    if (end == std::string::npos) throw Error("pickle: truncated");
    std::string s = b_.substr(at_, end - at_);
    at_ = end + 1;
    return s;
  }
  uint32_t Uint(int n) {  // little-endian, n <= 4 bytes
    Need(static_cast<size_t>(n));
    uint32_t v = 0;
    std::memcpy(&v, b_.data() + at_, static_cast<size_t>(n));
    at_ += static_cast<size_t>(n);
    return v;
  }

  // ---- the stack ----
  PyPtr Pop() {  // never below the innermost mark
    if (stack_.empty() || (!marks_.empty() && stack_.size() == marks_.back())) throw Error("pickle: stack underflow");
    PyPtr v = stack_.back();
    stack_.pop_back();
    return v;
  }
  std::vector<PyPtr> PopMark() {  // everything above the innermost mark, and the mark
    if (marks_.empty()) throw Error("pickle: no mark");
    std::vector<PyPtr> items(stack_.begin() + static_cast<std::ptrdiff_t>(marks_.back()), stack_.end());
    stack_.resize(marks_.back());
    marks_.pop_back();
    return items;
  }
  PyPtr& Top(const char* what) {  // the object an APPEND/SETITEM-like opcode works on
    if (stack_.empty()) throw Error(what);
    return stack_.back();
  }
  void Push(PyPtr v) { stack_.push_back(std::move(v)); }
  template <class T>
  void Push(Py::Kind kind, T Py::*field, T value) {
    PyPtr v = Make(kind);
    (*v).*field = std::move(value);
    Push(std::move(v));
  }
  void PushTuple(std::vector<PyPtr> items) { Push(Py::Kind::kTuple, &Py::items, std::move(items)); }

  // ---- opcode groups: each returns false for an opcode that is not its own (nothing read then) ----

  // None, booleans, integers, floats, strings, globals.
  bool Scalar(uint8_t op) {
    switch (op) {
      case 'N': Push(Make(Py::Kind::kNone)); return true;
      case 0x88: case 0x89: Push(Py::Kind::kBool, &Py::i, int64_t{op == 0x88}); return true;  // NEWTRUE, NEWFALSE
      case 'K': case 'M': case 'J': {  // BININT1, BININT2, BININT
        const uint32_t u = Uint(op == 'K' ? 1 : op == 'M' ? 2 : 4);
        Push(Py::Kind::kInt, &Py::i, op == 'J' ? static_cast<int64_t>(static_cast<int32_t>(u)) : static_cast<int64_t>(u));
        return true;
      }
      case 0x8a: {  // LONG1: a little-endian two's-complement integer of n bytes
        const uint8_t n = Byte();
        if (n > 8) throw Error("pickle: an integer wider than 64 bits");
        Need(n);
        uint64_t u = 0;
        for (int k = 0; k < n; ++k) u |= static_cast<uint64_t>(static_cast<uint8_t>(b_[at_ + k])) << (8 * k);
        if (n > 0 && n < 8 && (u >> (8 * n - 1)) & 1) u |= ~0ULL << (8 * n);
        at_ += n;
        Push(Py::Kind::kInt, &Py::i, static_cast<int64_t>(u));
        return true;
      }
      case 'G': {  // BINFLOAT, big-endian
        Need(8);
        uint64_t u = 0;
        for (int k = 0; k < 8; ++k) u = (u << 8) | static_cast<uint8_t>(b_[at_ + k]);
        at_ += 8;
        Push(Py::Kind::kFloat, &Py::f, std::bit_cast<double>(u));
        return true;
      }
      case 'X': {  // BINUNICODE
        const uint32_t n = Uint(4);
        Need(n);
        Push(Py::Kind::kStr, &Py::s, b_.substr(at_, n));
        at_ += n;
        return true;
      }
      case 'c': {  // GLOBAL
        const std::string module = Line();
        Push(Py::Kind::kGlobal, &Py::s, module + "." + Line());
        return true;
      }
      default: return false;
    }
  }

  // BINPUT, LONG_BINPUT, BINGET, LONG_BINGET.
  bool Memo(uint8_t op) {
    switch (op) {
      case 'q': case 'r': {
        const uint32_t k = Uint(op == 'q' ? 1 : 4);
        memo_[k] = Top("pickle: stack underflow");
        return true;
      }
      case 'h': case 'j': {
        const auto it = memo_.find(Uint(op == 'h' ? 1 : 4));
        if (it == memo_.end()) throw Error("pickle: a memo entry is read before it is written");
        Push(it->second);
        return true;
      }
      default: return false;
    }
  }

  // Tuples, lists and dicts, and what fills them.
  bool Container(uint8_t op) {
    switch (op) {
      case ')': PushTuple({}); return true;          // EMPTY_TUPLE
      case 't': PushTuple(PopMark()); return true;   // TUPLE
      case 0x85: case 0x86: case 0x87: {            // TUPLE1..3
        std::vector<PyPtr> items(op - 0x84);
        for (size_t k = items.size(); k-- > 0;) items[k] = Pop();
        PushTuple(std::move(items));
        return true;
      }
      case ']': Push(Make(Py::Kind::kList)); return true;  // EMPTY_LIST
      case '}': Push(Make(Py::Kind::kDict)); return true;  // EMPTY_DICT
      case 'a': {  // APPEND
        PyPtr v = Pop();
        if (stack_.empty() || stack_.back()->kind != Py::Kind::kList) throw Error("pickle: APPEND on a non-list");
        stack_.back()->items.push_back(v);
        return true;
      }
      case 'e': {  // APPENDS
        std::vector<PyPtr> items = PopMark();
        if (stack_.empty() || stack_.back()->kind != Py::Kind::kList) throw Error("pickle: APPENDS on a non-list");
        for (PyPtr& v : items) stack_.back()->items.push_back(v);
        return true;
      }
      case 's': {  // SETITEM
        PyPtr v = Pop(), k = Pop();
        SetItems(Top("pickle: stack underflow"), {k, v});
        return true;
      }
      case 'u': {  // SETITEMS
        std::vector<PyPtr> kv = PopMark();
        SetItems(Top("pickle: stack underflow"), kv);
        return true;
      }
      default: return false;
    }
  }
  static void SetItems(const PyPtr& dict, const std::vector<PyPtr>& kv) {
    if (!dict || (dict->kind != Py::Kind::kDict)) throw Error("pickle: SETITEMS on a non-dict");
    for (size_t k = 0; k + 1 < kv.size(); k += 2) dict->entries.emplace_back(kv[k], kv[k + 1]);
  }

  // Module objects, their attributes, tensor storages and the callables that build tensors.
  bool Object(uint8_t op) {
    switch (op) {
      case 0x81: {  // NEWOBJ: cls(*args), here a module object (its attributes come with BUILD)
        Pop();  // args
        PyPtr cls = Pop();
        if (cls->kind != Py::Kind::kGlobal) throw Error("pickle: NEWOBJ of a non-class");
        Push(Py::Kind::kObject, &Py::s, cls->s);
        return true;
      }
      case 'b': {  // BUILD: the object's state (a dict of attributes)
        PyPtr state = Pop();
        if (stack_.empty() || stack_.back()->kind != Py::Kind::kObject || state->kind != Py::Kind::kDict)
          throw Error("pickle: BUILD of something other than a module's attribute dict");
        stack_.back()->entries = state->entries;
        return true;
      }
      case 'Q': Push(Storage(Pop())); return true;  // BINPERSID
      case 'R': {  // REDUCE: callable(*args)
        PyPtr args = Pop(), fn = Pop();
        Push(Reduce(fn, args));
        return true;
      }
      default: return false;
    }
  }

  // A persistent reference: ('storage', storage class, key, device, numel).
  PyPtr Storage(const PyPtr& pid) const {
    if (pid->kind != Py::Kind::kTuple || pid->items.size() != 5 || pid->items[0]->kind != Py::Kind::kStr ||
        pid->items[0]->s != "storage" || pid->items[1]->kind != Py::Kind::kGlobal ||
        pid->items[2]->kind != Py::Kind::kStr || pid->items[3]->kind != Py::Kind::kStr ||
        pid->items[4]->kind != Py::Kind::kInt)
      throw Error("pickle: a persistent reference that is not a tensor storage");
    PyPtr st = Make(Py::Kind::kStorage);
    st->type = pid->items[1]->s;
    st->s = pid->items[2]->s;
    st->i = pid->items[4]->i;
    if (st->i < 0 || st->i > (int64_t{1} << 40)) throw Error("storage " + st->s + ": an impossible element count");
    if (st->type != "torch.FloatStorage") throw Error("storage " + st->s + " is a " + st->type + ", not float32");
    const std::string& device = pid->items[3]->s;
    // Python's torch.save writes a cuda storage's bytes as they are on the host: same layout.
    if (device != "cpu" && !(python_ && device.rfind("cuda", 0) == 0))
      throw Error("storage " + st->s + " is on device " + device);
    return st;
  }

  // The callables a module tree of float tensors calls; anything else is refused by name.
  PyPtr Reduce(const PyPtr& fn, const PyPtr& args) const {
    if (fn->kind != Py::Kind::kGlobal || args->kind != Py::Kind::kTuple) throw Error("pickle: REDUCE of a non-callable");
    if (fn->s == "collections.OrderedDict") return Make(Py::Kind::kDict);
    if (python_ && fn->s == "torch._utils._rebuild_parameter") {
      // (tensor, requires_grad, backward hooks): the parameter is its tensor
      if (args->items.empty() || args->items[0]->kind != Py::Kind::kTensor)
        throw Error("pickle: a parameter that is not a tensor");
      return args->items[0];
    }
    if (python_ && (fn->s == "__builtin__.set" || fn->s == "builtins.set"))
      return Make(Py::Kind::kList);  // a module's set of non-persistent buffer names: unused
    if (fn->s != "torch._utils._rebuild_tensor_v2") throw Error("pickle: unsupported callable " + fn->s);
    // (storage, storage offset, size, stride, requires_grad, backward hooks[, metadata])
    if (args->items.size() < 4 || args->items[0]->kind != Py::Kind::kStorage || args->items[1]->kind != Py::Kind::kInt)
      throw Error("pickle: a tensor with unexpected arguments");
    PyPtr t = Make(Py::Kind::kTensor);
    t->storage = args->items[0];
    t->i = args->items[1]->i;
    t->shape = Ints(args->items[2], "size");
    t->stride = Ints(args->items[3], "stride");
    if (t->shape.size() != t->stride.size()) throw Error("pickle: a tensor's size and stride differ in length");
    return t;
  }

  const std::string& b_;
  const bool python_;
  size_t at_ = 0;
  std::vector<PyPtr> stack_;
  std::vector<size_t> marks_;  // stack sizes at each MARK
  std::map<uint32_t, PyPtr> memo_;
};

// Runs the pickle in `b` and returns its result (Unpickler).
PyPtr Unpickle(const std::string& b, bool python = false) { return Unpickler(b, python).Run(); }

// The values of tensor `t` (named `name`) from its storage entry, strides applied, bounds checked.
template <class Entry>
ArchiveTensor ReadTensor(const Py& t, const std::string& name, Entry&& entry) {
  const std::string_view data = entry("data/" + t.storage->s);
  if (static_cast<int64_t>(data.size()) != 4 * t.storage->i)
    throw Error("storage " + t.storage->s + " of " + name + " holds " + std::to_string(data.size()) +
                " bytes, not the " + std::to_string(4 * t.storage->i) + " its reference says");
  ArchiveTensor a;
  a.shape = t.shape;
  int64_t count = 1, last = t.i;  // elements; the farthest storage index reached
  for (size_t d = 0; d < t.shape.size(); ++d) {
    if (t.shape[d] < 0 || t.stride[d] < 0 || t.shape[d] > (int64_t{1} << 31)) throw Error(name + ": a negative or huge size or stride");
    count *= t.shape[d];
    if (count > (int64_t{1} << 31)) throw Error(name + ": too many elements");
    if (t.shape[d] > 0) last += (t.shape[d] - 1) * t.stride[d];
  }
  if (t.i < 0 || (count > 0 && last >= t.storage->i))
    throw Error(name + ": reaches past the end of its storage " + t.storage->s);
  // A parameter holds no more elements than its storage (no stride-0 broadcast): the file's size
  // bounds what is allocated.
  if (count > t.storage->i) throw Error(name + ": more elements than its storage " + t.storage->s + " holds");
  a.values.resize(static_cast<size_t>(count));
  std::vector<int64_t> index(t.shape.size(), 0);
  for (int64_t k = 0; k < count; ++k) {
    int64_t at = t.i;
    for (size_t d = 0; d < index.size(); ++d) at += index[d] * t.stride[d];
    std::memcpy(&a.values[static_cast<size_t>(k)], data.data() + 4 * at, 4);
    for (size_t d = index.size(); d-- > 0;) {  // the next index, last dimension fastest (row-major)
      if (++index[d] < t.shape[d]) break;
      index[d] = 0;
    }
  }
  return a;
}

}  // namespace

namespace {

// The zip archive in memory and its one <dir>/data.pkl (dir: the name the file was saved under).
struct Archive {
  std::string bytes;
  std::map<std::string, ZipEntry> entries;
  std::string dir;
  explicit Archive(const std::string& path) {
    bytes = ReadInputFile(path, "checkpoint file", std::size_t{1} << 30);  // a regular file, bounded
    entries = ZipEntries(bytes);
    for (const auto& [name, where] : entries) {
      const size_t slash = name.find('/');
      if (slash != std::string::npos && name.substr(slash) == "/data.pkl") {
        if (!dir.empty()) throw Error("zip: more than one data.pkl");
        dir = name.substr(0, slash);
      }
    }
    if (dir.empty()) throw Error("zip: no data.pkl (not a torch::save archive)");
  }
  std::string_view entry(const std::string& name) const {
    const auto it = entries.find(dir + "/" + name);
    if (it == entries.end()) throw Error("zip: entry " + dir + "/" + name + " is missing");
    if (!it->second.stored) throw Error("zip: entry " + dir + "/" + name + " is compressed (torch::save stores it)");
    const std::string_view data = std::string_view(bytes).substr(it->second.data, it->second.size);
    if (Crc32(data) != it->second.crc32)
      throw Error("zip: entry " + dir + "/" + name + " fails its CRC-32 check (the file is damaged)");
    return data;
  }
};

}  // namespace

std::map<std::string, ArchiveTensor> ReadTorchArchive(const std::string& path) {
  const Archive archive(path);
  auto entry = [&](const std::string& name) { return archive.entry(name); };
  const PyPtr root = Unpickle(std::string(entry("data.pkl")));
  if (!root || root->kind != Py::Kind::kObject) throw Error("pickle: the archive does not hold a module");
  std::map<std::string, ArchiveTensor> out;
  // Depth-first over the module tree: attributes that are tensors, then submodules' by dotted name.
  auto walk = [&](auto&& self, const Py& module, const std::string& prefix, int depth) -> void {
    if (depth > 64) throw Error("pickle: modules nested too deep");
    for (const auto& [key, value] : module.entries) {
      if (key->kind != Py::Kind::kStr) throw Error("pickle: a module attribute without a name");
      const std::string name = prefix + key->s;
      if (value->kind == Py::Kind::kObject) {
        self(self, *value, name + ".", depth + 1);
        continue;
      }
      if (value->kind != Py::Kind::kTensor) continue;  // other attributes (flags, ...) are not parameters
      out[name] = ReadTensor(*value, name, entry);
    }
  };
  walk(walk, *root, "", 0);
  return out;
}

PythonModuleArchive ReadPythonModuleArchive(const std::string& path) {
  const Archive archive(path);
  auto entry = [&](const std::string& name) { return archive.entry(name); };
  const PyPtr root = Unpickle(std::string(entry("data.pkl")), /*python=*/true);
  if (!root || root->kind != Py::Kind::kObject) throw Error("pickle: the archive does not hold a module");
  PythonModuleArchive out;
  auto dotted = [](const std::string& prefix, const std::string& key) { return prefix.empty() ? key : prefix + "." + key; };
  // A module's state: _parameters and _buffers (name -> tensor or None), _modules (name -> module), and
  // plain attributes. A module reached twice (RL-RVO's actor and critic share one rnn_reader) is read
  // under both names.
  auto walk = [&](auto&& self, const Py& module, const std::string& prefix, int depth) -> void {
    if (depth > 64) throw Error("pickle: modules nested too deep");
    out.classes[prefix] = module.s;
    for (const auto& [key, value] : module.entries) {
      if (key->kind != Py::Kind::kStr) throw Error("pickle: a module attribute without a name");
      const std::string& k = key->s;
      if (k == "_parameters" || k == "_buffers" || k == "_modules") {
        if (value->kind != Py::Kind::kDict) throw Error("pickle: " + dotted(prefix, k) + " is not a dict");
        for (const auto& [name, item] : value->entries) {
          if (name->kind != Py::Kind::kStr) throw Error("pickle: an entry of " + dotted(prefix, k) + " without a name");
          const std::string full = dotted(prefix, name->s);
          if (item->kind == Py::Kind::kNone) continue;  // an unset parameter (a Linear without bias)
          if (k == "_modules") {
            if (item->kind != Py::Kind::kObject) throw Error("pickle: " + full + " is not a module");
            self(self, *item, full, depth + 1);
          } else {
            if (item->kind != Py::Kind::kTensor) throw Error("pickle: " + full + " is not a tensor");
            out.tensors[full] = ReadTensor(*item, full, entry);
          }
        }
        continue;
      }
      switch (value->kind) {
        case Py::Kind::kStr: out.attributes[dotted(prefix, k)] = value->s; break;
        case Py::Kind::kInt: out.attributes[dotted(prefix, k)] = std::to_string(value->i); break;
        case Py::Kind::kBool: out.attributes[dotted(prefix, k)] = value->i ? "True" : "False"; break;
        case Py::Kind::kFloat: {
          char buf[32];
          std::snprintf(buf, sizeof buf, "%.17g", value->f);
          out.attributes[dotted(prefix, k)] = buf;
          break;
        }
        case Py::Kind::kObject:  // a module held as a plain attribute (RL-RVO's rnn_reader): walked too
          self(self, *value, dotted(prefix, k), depth + 1);
          break;
        default: break;  // hooks, weight lists, tuples: not needed
      }
    }
  };
  walk(walk, *root, "", 0);
  return out;
}

}  // namespace swarmnav
