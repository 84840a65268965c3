#include "cmcl/localization/huge_buffer.hpp"

#include <sys/mman.h>

#include <cstdint>
#include <new>

namespace cmcl::localization {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}

HugeBuffer::~HugeBuffer() {
  if (mapping_ != nullptr) ::munmap(mapping_, mapping_bytes_);
}

void HugeBuffer::reserve(std::size_t count) {
  if (count <= capacity_) return;
  if (mapping_ != nullptr) ::munmap(mapping_, mapping_bytes_);
  mapping_ = nullptr;
  data_ = nullptr;
  capacity_ = 0;
  const std::size_t bytes = (count * sizeof(double) + kHugePage - 1) / kHugePage * kHugePage;
  // One huge page more than needed, so that the buffer can start on a huge-page boundary.
  const std::size_t mapped = bytes + kHugePage;
  void* p = ::mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  mapping_ = p;
  mapping_bytes_ = mapped;
  const auto address = reinterpret_cast<std::uintptr_t>(p);
  auto* aligned = reinterpret_cast<char*>((address + kHugePage - 1) / kHugePage * kHugePage);
  ::madvise(aligned, bytes, MADV_HUGEPAGE);  // a hint: where huge pages are off, 4 kB pages serve
  data_ = reinterpret_cast<double*>(aligned);
  capacity_ = bytes / sizeof(double);
}

}  // namespace cmcl::localization
