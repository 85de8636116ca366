// gsbump render: a GL buffer whose contents the CPU writes once, straight into its storage.
//
// A vertex or index buffer is written in place by a writer (no vector in between, no
// second copy), in one of two stores, whichever the current context offers:
//   kPinned  where GL_AMD_pinned_memory is exposed (Mesa's llvmpipe): host memory the
//            buffer owns, aligned to 2 MiB and advised for huge pages (adviseHugePages,
//            core/method_tangents.h) before the writer's first touch, then handed to GL
//            (GL_EXTERNAL_VIRTUAL_MEMORY_BUFFER_AMD), which draws from it in place;
//   kMapped  elsewhere: immutable storage with GL_MAP_WRITE_BIT, mapped whole, written,
//            unmapped.
// Why not glNamedBufferStorage with data: llvmpipe zero-fills every store it allocates
// (with or without data) in fresh 4 KiB pages before anything is copied in, and on the
// virtual machines this project is measured on the first touch of fresh memory is the
// cost (docs/results.md, "Setup at 1M triangles, where the time goes").
//
// The writer fills elements [begin, end) of the buffer at out (element 0); it is called
// for disjoint ranges covering [0, count), from `threads` threads (1 or 2) where the
// buffer is at least kThreadedBytes, so it must only write its own range. The renderer
// writes on one: two were not measurably faster on the 2-core machine of
// docs/results.md (benchmarks/setup_cost_bench.cpp). A store of 0 elements keeps one
// (a zero-sized store cannot be bound); a GPU-written buffer (no writer) is left
// uninitialised in kPinned and zero in kMapped, as GL leaves it.
//
// Preconditions: a current GL 4.5 context, the same one that deletes the buffer.
#pragma once

#include <cstddef>
#include <functional>

#include "render/gl.h"

namespace gsb {

enum class BufferStore { kPinned, kMapped };

// The store this context offers for large buffers: kPinned where GL_AMD_pinned_memory is
// among its extensions, else kMapped.
BufferStore contextBufferStore();

class FilledBuffer {
 public:
  using Writer = std::function<void(void* out, std::size_t begin, std::size_t end)>;
  static constexpr std::size_t kThreadedBytes = std::size_t(8) << 20;

  // `count` elements of `elementBytes`, written by `write` (none: storage the GPU writes).
  FilledBuffer(std::size_t count, std::size_t elementBytes, const Writer& write, BufferStore store, unsigned threads = 1);
  ~FilledBuffer();
  FilledBuffer(FilledBuffer&& other) noexcept;
  FilledBuffer& operator=(FilledBuffer&&) = delete;
  FilledBuffer(const FilledBuffer&) = delete;
  FilledBuffer& operator=(const FilledBuffer&) = delete;

  GLuint id() const { return id_; }
  std::size_t bytes() const { return bytes_; }

 private:
  GLuint id_ = 0;
  std::size_t bytes_ = 0;
  void* host_ = nullptr;  // kPinned: the storage GL draws from, freed after the buffer
};

// `count` records of T, record k = at(k).
template <class T, class At>
FilledBuffer filledBuffer(std::size_t count, const At& at, BufferStore store, unsigned threads = 1) {
  return FilledBuffer(
      count, sizeof(T),
      [&at](void* out, std::size_t begin, std::size_t end) {
        T* o = static_cast<T*>(out);
        for (std::size_t k = begin; k < end; ++k) o[k] = at(k);
      },
      store, threads);
}

}  // namespace gsb
