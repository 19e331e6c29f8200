#pragma once
// An allocator that starts each large array at its own offset within a page. Why: glibc maps
// every large block afresh, at a page's start plus 16 B, so one disc's entries of all the
// per-disc arrays (structure of arrays) sit at the same page offset. They then share one L1
// cache set (a dozen arrays read together overflow its ways) and look alike to the core's
// 4 KiB store-to-load check, which stalls a load behind an unrelated store. Staggering the
// starts by whole cache lines removes both. Addresses never reach the results: the same bits.
#include <atomic>
#include <cstddef>
#include <new>
#include <vector>

namespace chipdem {

// The next large block's offset into its page: 1 to 63 lines, each next block 5 lines on (5 and
// 63 are coprime: all 63 are used before one repeats). One count for all element types.
inline std::size_t nextStaggeredOffset(std::size_t line) {
  static std::atomic<unsigned> count{0};
  const unsigned c = count.fetch_add(1, std::memory_order_relaxed);
  return line * (1 + (5 * c) % 63);
}

template <class T>
struct StaggeredAllocator {
  using value_type = T;
  // Smaller blocks come from the heap's bins, at no common offset.
  static constexpr std::size_t kStaggeredFrom = 64 * 1024;  // bytes
  static constexpr std::size_t kPage = 4096, kLine = 64;

  StaggeredAllocator() = default;
  template <class U>
  StaggeredAllocator(const StaggeredAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < kStaggeredFrom) return static_cast<T*>(::operator new(bytes));
    const std::size_t offset = nextStaggeredOffset(kLine);
    char* block = static_cast<char*>(::operator new(bytes + offset, std::align_val_t(kPage)));
    char* data = block + offset;
    reinterpret_cast<std::size_t*>(data)[-1] = offset;  // offset >= kLine: room for it
    return reinterpret_cast<T*>(data);
  }
  void deallocate(T* p, std::size_t n) {
    if (n * sizeof(T) < kStaggeredFrom) {
      ::operator delete(p);
      return;
    }
    char* data = reinterpret_cast<char*>(p);
    ::operator delete(data - reinterpret_cast<std::size_t*>(data)[-1], std::align_val_t(kPage));
  }
  friend bool operator==(const StaggeredAllocator&, const StaggeredAllocator&) { return true; }
  friend bool operator!=(const StaggeredAllocator&, const StaggeredAllocator&) { return false; }
};

// A per-disc or per-bond property array of the engine's step (engine/model).
template <class T>
using StaggeredVector = std::vector<T, StaggeredAllocator<T>>;

}  // namespace chipdem
