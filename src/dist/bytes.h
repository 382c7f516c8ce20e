// Values to bytes and back, for results sent between ranks (dist/job.h): fixed-size values copied bit
// for bit (doubles stay exact, infinities included), strings and vectors with their length first.
#pragma once

#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "dist/job.h"

namespace swarmnav::dist {

class ByteWriter {
 public:
  template <typename T>
  ByteWriter& Put(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&v), sizeof v);
    return *this;
  }
  ByteWriter& Put(const std::string& s) {
    Put(static_cast<unsigned long long>(s.size()));
    out_ += s;
    return *this;
  }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

class ByteReader {
 public:
  explicit ByteReader(const std::string& in) : in_(in) {}
  template <typename T>
  T Get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T v;
    Need(sizeof v);
    std::memcpy(&v, in_.data() + at_, sizeof v);
    at_ += sizeof v;
    return v;
  }
  std::string GetString() {
    const auto n = Get<unsigned long long>();
    Need(n);
    std::string s = in_.substr(at_, n);
    at_ += n;
    return s;
  }
  bool done() const { return at_ == in_.size(); }

 private:
  void Need(size_t n) const {
    if (n > in_.size() - at_) throw std::runtime_error("dist: truncated message from another rank");
  }
  const std::string& in_;
  size_t at_ = 0;
};

// The round-robin schedule of an MPI job: this rank's share of items 0..n-1 (i ≡ rank mod size).
std::vector<size_t> MyShare(size_t n);

// After each rank has filled its share of `items` (MyShare), every rank holds all of them: `put(writer,
// item)` encodes one, `get(reader)` decodes one. A job of one process returns at once.
template <typename T, typename Put, typename Get>
void AllGatherShares(std::vector<T>& items, Put put, Get get) {
  if (!Active()) return;
  ByteWriter w;
  for (size_t i : MyShare(items.size())) put(w, items[i]);
  const std::vector<std::string> all = AllGather(w.bytes());
  for (int r = 0; r < Size(); ++r) {
    ByteReader in(all[r]);
    for (size_t i = r; i < items.size(); i += Size()) items[i] = get(in);
    if (!in.done()) throw std::runtime_error("dist: rank " + std::to_string(r) + " sent more results than scheduled");
  }
}

}  // namespace swarmnav::dist
