// The global operator new and delete of the planner's executables, ffplan
// and ffplan_serve (linked into each; nmr_planning itself and the programs
// that embed it keep the standard allocator).
//
// Memory for a run that often lasts a few milliseconds. The planner's data
// are many small vectors (one per precondition, add and delete list of every
// ground action), built once and freed together at the end; glibc's malloc
// and free cost about 150 instructions per pair there. Worse, on the
// virtual machines this runs on, every first touch of a 4 KiB page costs
// 11-13 us (a page fault), and a small problem touches 150-250 of them: more
// than all its computing. So these programs replace the global operator new
// and delete with an allocator that takes its memory in 2 MiB-aligned
// chunks marked MADV_HUGEPAGE (one fault for the whole chunk when the
// kernel has a transparent huge page, about 0.2 ms measured; 4 KiB pages
// otherwise, as before) and recycles blocks through free lists per size
// class: 16-byte classes up to 4 KiB, powers of two up to 256 KiB; larger
// blocks go to malloc, told to keep them in its heap once freed. Each block
// carries a 16-byte header with its class, for unsized deletes. Memory is never
// returned: ffplan_serve, which plans one problem after another, reuses the
// pages the largest problem so far touched instead of faulting them in again
// (glibc's malloc gave large blocks back to the kernel at every free: 1.6-2.3
// ms a request on a 34-waypoint AUV problem, against 0.3 ms on a 6-waypoint
// one). It is single-threaded, as both programs are. A build with
// AddressSanitizer, which must see every allocation, keeps the standard
// allocator.
#include <malloc.h>
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#ifndef __SANITIZE_ADDRESS__
namespace {

constexpr std::size_t kAlign = 16;  // __STDCPP_DEFAULT_NEW_ALIGNMENT__
constexpr std::size_t kMaxSmall = 4096;
constexpr std::size_t kSmallClasses = kMaxSmall / kAlign + 1;  // 1..256
constexpr int kMediumShiftFirst = 13;                          // 8 KiB
constexpr int kMediumShiftLast = 18;                           // 256 KiB
constexpr std::size_t kClasses =
    kSmallClasses + (kMediumShiftLast - kMediumShiftFirst + 1);
constexpr std::size_t kChunk = std::size_t{2} << 20;
constexpr std::size_t kLarge = 0;  // the class of a block from malloc

struct FreeBlock {
  FreeBlock* next;
};

FreeBlock* free_lists[kClasses];
char* chunk_next = nullptr;
char* chunk_end = nullptr;

// Bytes of a block of class `cls`, header included.
std::size_t BlockBytes(std::size_t cls) {
  if (cls < kSmallClasses) return (cls + 1) * kAlign;
  return (std::size_t{1} << (kMediumShiftFirst + (cls - kSmallClasses))) +
         kAlign;
}

// A fresh chunk; the rest of the previous one (less than the request) is
// dropped.
void NewChunk() {
  // Twice the size, so that an aligned chunk lies inside; the rest is
  // unmapped.
  void* m = mmap(nullptr, 2 * kChunk, PROT_READ | PROT_WRITE,
                 MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (m == MAP_FAILED) throw std::bad_alloc();
  char* begin = static_cast<char*>(m);
  char* end = begin + 2 * kChunk;
  // Rounded up by pointer arithmetic (an integer cast back to a pointer
  // hides where it points from the optimiser).
  const std::uintptr_t misalignment =
      reinterpret_cast<std::uintptr_t>(begin) & (kChunk - 1);
  char* aligned = misalignment == 0 ? begin : begin + (kChunk - misalignment);
  if (aligned > begin) munmap(begin, aligned - begin);
  if (aligned + kChunk < end) munmap(aligned + kChunk, end - aligned - kChunk);
  madvise(aligned, kChunk, MADV_HUGEPAGE);  // advice: failure is harmless
  chunk_next = aligned;
  chunk_end = aligned + kChunk;
}

void* Allocate(std::size_t size) {
  std::size_t cls;
  if (size <= kMaxSmall) {
    cls = size == 0 ? 1 : (size + kAlign - 1) / kAlign;
  } else if (size <= (std::size_t{1} << kMediumShiftLast)) {
    int shift = kMediumShiftFirst;
    while ((std::size_t{1} << shift) < size) ++shift;
    cls = kSmallClasses + (shift - kMediumShiftFirst);
  } else {
    static const bool kept = [] {
      // Large blocks from the heap rather than mapped one by one, and a
      // freed heap top not given back.
      return mallopt(M_MMAP_THRESHOLD, 1 << 30) == 1 &&
             mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
    }();
    static_cast<void>(kept);  // advice: failure is harmless
    char* raw = static_cast<char*>(std::malloc(size + kAlign));
    if (raw == nullptr) throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(raw) = kLarge;
    return raw + kAlign;
  }
  if (FreeBlock* block = free_lists[cls]) {
    free_lists[cls] = block->next;
    return block;
  }
  const std::size_t bytes = BlockBytes(cls);
  if (static_cast<std::size_t>(chunk_end - chunk_next) < bytes) NewChunk();
  char* raw = chunk_next;
  chunk_next += bytes;
  *reinterpret_cast<std::size_t*>(raw) = cls;
  return raw + kAlign;
}

void Release(void* p) {
  if (p == nullptr) return;
  char* raw = static_cast<char*>(p) - kAlign;
  const std::size_t cls = *reinterpret_cast<std::size_t*>(raw);
  if (cls == kLarge) {
    std::free(raw);
    return;
  }
  FreeBlock* block = static_cast<FreeBlock*>(p);
  block->next = free_lists[cls];
  free_lists[cls] = block;
}

}  // namespace

void* operator new(std::size_t size) { return Allocate(size); }
void* operator new[](std::size_t size) { return Allocate(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return Allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return Allocate(size);
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { Release(p); }
void operator delete[](void* p) noexcept { Release(p); }
void operator delete(void* p, std::size_t) noexcept { Release(p); }
void operator delete[](void* p, std::size_t) noexcept { Release(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { Release(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { Release(p); }
#endif  // __SANITIZE_ADDRESS__
