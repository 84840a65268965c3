#pragma once
/// Scratch memory for large kernel matrices, asking the kernel for transparent huge pages.
///
/// A fresh 8 MB kernel matrix in 4 kB pages costs 2048 page faults on first touch, which on a
/// virtual machine took 20 ms, five times the Compress++ work itself (docs/benchmarks.md). In
/// 2 MB pages it costs four. The contents are uninitialised; growing discards them.

#include <cstddef>

namespace cmcl::localization {

class HugeBuffer {
 public:
  HugeBuffer() = default;
  ~HugeBuffer();
  HugeBuffer(const HugeBuffer&) = delete;
  HugeBuffer& operator=(const HugeBuffer&) = delete;

  /// Room for at least `count` doubles; the old contents are lost when it grows.
  /// Throws std::bad_alloc when the memory cannot be mapped.
  void reserve(std::size_t count);
  double* data() { return data_; }
  const double* data() const { return data_; }

 private:
  void* mapping_ = nullptr;
  std::size_t mapping_bytes_ = 0;
  double* data_ = nullptr;
  std::size_t capacity_ = 0;
};

}  // namespace cmcl::localization
