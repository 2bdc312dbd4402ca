#pragma once
// HugePageAllocator: a std::allocator for the few containers that grow to hundreds of
// megabytes and are accessed at random (the saved map's voxel table and sums). Blocks of at
// least 2 MiB are aligned to 2 MiB and advised as transparent huge pages (madvise, Linux),
// so that the kernel maps them 2 MiB at a time: a 4 KiB page per fault and per TLB entry
// made page faults alone a quarter of building the drive's map. Smaller blocks, and systems
// where transparent huge pages are off, get ordinary memory.
#include <cstddef>
#include <cstdlib>
#include <new>

#include <sys/mman.h>

namespace liosam {

template <typename T>
struct HugePageAllocator {
  using value_type = T;
  static constexpr std::size_t kHugePage = std::size_t{2} << 20;

  HugePageAllocator() = default;
  template <typename U>
  HugePageAllocator(const HugePageAllocator<U>&) {}  // NOLINT: rebinding, as std::allocator

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kHugePage) return static_cast<T*>(::operator new(bytes));
    const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
    void* p = std::aligned_alloc(kHugePage, rounded);
    if (p == nullptr) throw std::bad_alloc();
    madvise(p, rounded, MADV_HUGEPAGE);  // advice only: on failure the pages are ordinary
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kHugePage) {
      ::operator delete(p);
    } else {
      std::free(p);
    }
  }
  template <typename U>
  bool operator==(const HugePageAllocator<U>&) const { return true; }
  template <typename U>
  bool operator!=(const HugePageAllocator<U>&) const { return false; }
};

}  // namespace liosam
