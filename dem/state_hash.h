// dem/state_hash.h
// 64-bit FNV-1a over raw bytes: a cheap, portable, deterministic fingerprint of bit patterns
// (Box2D's determinism test hashes the final state the same way).
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

namespace dem {

class Fnv1a64 {
 public:
  void Bytes(const void* data, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < n; ++k) {
      h_ ^= b[k];
      h_ *= 1099511628211ull;
    }
  }
  template <typename T>
  void Value(const T& v) {
    Bytes(&v, sizeof(T));
  }
  template <typename T>
  void Array(const std::vector<T>& v) {
    Value(static_cast<std::uint64_t>(v.size()));
    if (!v.empty()) Bytes(v.data(), v.size() * sizeof(T));
  }
  std::uint64_t digest() const { return h_; }

 private:
  std::uint64_t h_ = 14695981039346656037ull;
};

}  // namespace dem
