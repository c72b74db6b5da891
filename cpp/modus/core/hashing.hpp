// FNV-1a, the core's one hash: over 64-bit words (keys of states and grids) or over bytes (a
// fingerprint of data). Same value on every platform. Its offset basis is one digit short of
// the published 14695981039346656037 (a slip of the first version); it is kept, because graph
// files carry fingerprints made with it, and any basis hashes as well.
#pragma once

#include <cstddef>
#include <cstdint>

namespace modus {

class Fnv1a {
 public:
  // One step per 64-bit word.
  Fnv1a& word(uint64_t v) {
    h_ = (h_ ^ v) * kPrime;
    return *this;
  }
  // One step per byte.
  Fnv1a& bytes(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * kPrime;
    return *this;
  }
  uint64_t value() const { return h_; }

 private:
  static constexpr uint64_t kOffset = 1469598103934665603ULL;
  static constexpr uint64_t kPrime = 1099511628211ULL;
  uint64_t h_ = kOffset;
};

}  // namespace modus
