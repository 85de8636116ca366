#include "render/filled_buffer.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <thread>

#include <gsbump/core/method_tangents.h>

namespace gsb {
namespace {

constexpr GLenum kExternalVirtualMemoryBufferAmd = 0x9160;  // GL_AMD_pinned_memory
constexpr std::size_t kHugePage = std::size_t(2) << 20;

void writeAll(const FilledBuffer::Writer& write, void* out, std::size_t count, std::size_t bytes, unsigned threads) {
  if (!write) return;
  if (threads < 2 || bytes < FilledBuffer::kThreadedBytes || count < 2) {
    write(out, 0, count);
    return;
  }
  const std::size_t half = count / 2;
  std::thread second([&] { write(out, half, count); });
  write(out, 0, half);
  second.join();
}

}  // namespace

BufferStore contextBufferStore() {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint k = 0; k < n; ++k)
    if (std::strcmp(reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(k))), "GL_AMD_pinned_memory") == 0)
      return BufferStore::kPinned;
  return BufferStore::kMapped;
}

FilledBuffer::FilledBuffer(std::size_t count, std::size_t elementBytes, const Writer& write, BufferStore store, unsigned threads)
    : bytes_(std::max<std::size_t>(count, 1) * elementBytes) {
  glCreateBuffers(1, &id_);
  if (store == BufferStore::kPinned) {
    const std::size_t align = bytes_ >= kHugePage ? kHugePage : std::size_t(4096);
    host_ = std::aligned_alloc(align, (bytes_ + align - 1) / align * align);
    if (host_) {
      adviseHugePages(host_, bytes_);
      writeAll(write, host_, count, bytes_, threads);
      glBindBuffer(kExternalVirtualMemoryBufferAmd, id_);
      glBufferData(kExternalVirtualMemoryBufferAmd, GLsizeiptr(bytes_), host_, GL_STATIC_DRAW);
      glBindBuffer(kExternalVirtualMemoryBufferAmd, 0);
      return;
    }
  }
  glNamedBufferStorage(id_, GLsizeiptr(bytes_), nullptr, write ? GL_MAP_WRITE_BIT : 0);
  if (!write) return;
  void* out = glMapNamedBufferRange(id_, 0, GLsizeiptr(bytes_), GL_MAP_WRITE_BIT | GL_MAP_INVALIDATE_BUFFER_BIT);
  if (!out) return;  // a GL error, which the caller's debug log reports
  adviseHugePages(out, bytes_);
  writeAll(write, out, count, bytes_, threads);
  glUnmapNamedBuffer(id_);
}

FilledBuffer::FilledBuffer(FilledBuffer&& other) noexcept : id_(other.id_), bytes_(other.bytes_), host_(other.host_) {
  other.id_ = 0, other.host_ = nullptr;
}

FilledBuffer::~FilledBuffer() {
  if (id_) glDeleteBuffers(1, &id_);
  if (host_) {
    glFinish();  // the driver may still read the memory for draws in flight
    std::free(host_);
  }
}

}  // namespace gsb
