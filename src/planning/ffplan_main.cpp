// ffplan: the FF planning system's command line (see planning/ffplan.h).
//
// The planner's data are many small vectors (one per precondition, add and
// delete list of every ground action), built once and freed together at the
// end of a run that often lasts a few milliseconds; glibc's malloc and free
// cost about 150 instructions per pair there, a fifth of a small problem.
// This program therefore replaces the global operator new and delete with a
// size-class allocator: blocks of up to kMaxSmall bytes are carved from
// 1 MiB chunks and recycled through one free list per 16-byte class; larger
// ones go to malloc. It is single-threaded, as ffplan is; the library
// (nmr_planning, ffplan_serve) keeps the standard allocator, and so does a
// build with AddressSanitizer, which must see every allocation.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "nmr_deliberation/planning/ffplan.h"

#ifndef __SANITIZE_ADDRESS__
namespace {

constexpr std::size_t kAlign = 16;  // __STDCPP_DEFAULT_NEW_ALIGNMENT__
constexpr std::size_t kMaxSmall = 4096;
constexpr std::size_t kClasses = kMaxSmall / kAlign + 1;
constexpr std::size_t kChunk = std::size_t{1} << 20;

// Each block is preceded by a 16-byte header holding its class (0: large,
// from malloc), so that an unsized delete finds its list.
struct FreeBlock {
  FreeBlock* next;
};

FreeBlock* free_lists[kClasses];
char* chunk_next = nullptr;
char* chunk_end = nullptr;

void* Allocate(std::size_t size) {
  const std::size_t cls = size == 0 ? 1 : (size + kAlign - 1) / kAlign;
  if (cls >= kClasses) {
    char* raw = static_cast<char*>(std::malloc(size + kAlign));
    if (raw == nullptr) throw std::bad_alloc();
    *reinterpret_cast<std::size_t*>(raw) = 0;
    return raw + kAlign;
  }
  if (FreeBlock* block = free_lists[cls]) {
    free_lists[cls] = block->next;
    return block;
  }
  const std::size_t bytes = (cls + 1) * kAlign;
  if (static_cast<std::size_t>(chunk_end - chunk_next) < bytes) {
    char* chunk = static_cast<char*>(std::malloc(kChunk));
    if (chunk == nullptr) throw std::bad_alloc();
    // malloc aligns to 16; the remainder of the old chunk is dropped.
    chunk_next = chunk;
    chunk_end = chunk + kChunk;
  }
  char* raw = chunk_next;
  chunk_next += bytes;
  *reinterpret_cast<std::size_t*>(raw) = cls;
  return raw + kAlign;
}

void Release(void* p) {
  if (p == nullptr) return;
  char* raw = static_cast<char*>(p) - kAlign;
  const std::size_t cls = *reinterpret_cast<std::size_t*>(raw);
  if (cls == 0) {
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

int main(int argc, char** argv) {
  return nmr_deliberation::planning::RunFfplan(argc, argv, stdout, stderr);
}
