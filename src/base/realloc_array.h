// A growable array of trivially copyable values that can also give memory back.
//
// std::vector cannot shrink without allocating a second buffer and copying (momentarily holding both),
// which is exactly the peak a shrinking triangulation wants to avoid. realloc to a smaller size splits
// the block in place and returns the tail to the allocator, where the hierarchy's growing log reuses it.
#pragma once
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <type_traits>
#include <utility>

namespace rlod {

template <typename T>
class ReallocArray {
  static_assert(std::is_trivially_copyable<T>::value, "ReallocArray holds plain values");

 public:
  ReallocArray() = default;
  ReallocArray(const ReallocArray& other) { *this = other; }
  ReallocArray& operator=(const ReallocArray& other) {
    if (this != &other) {
      setSize(other.size_);
      if (size_) std::memcpy(data_, other.data_, size_ * sizeof(T));
    }
    return *this;
  }
  ReallocArray(ReallocArray&& other) noexcept { swap(other); }
  ReallocArray& operator=(ReallocArray&& other) noexcept {
    clear();
    swap(other);
    return *this;
  }
  ~ReallocArray() { std::free(data_); }

  // Takes over `n` values at `p`, a block from malloc (freed here with free()): a buffer handed over
  // by a caller is kept without a copy.
  static ReallocArray adopt(T* p, size_t n) {
    ReallocArray a;
    a.data_ = n ? p : nullptr;
    a.size_ = n;
    if (!n) std::free(p);
    return a;
  }
  static ReallocArray copyOf(const T* values, size_t n) {
    ReallocArray a;
    a.setSize(n);
    if (n) std::memcpy(a.data_, values, n * sizeof(T));
    return a;
  }

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T& operator[](size_t i) { return data_[i]; }
  const T& operator[](size_t i) const { return data_[i]; }

  // New elements (when growing) are set to `fill`; shrinking returns the tail to the allocator.
  void resize(size_t n, T fill = T()) {
    const size_t old = size_;
    setSize(n);
    for (size_t i = old; i < n; ++i) data_[i] = fill;
  }
  void assign(size_t n, T fill) {
    setSize(n);
    for (size_t i = 0; i < n; ++i) data_[i] = fill;
  }
  void clear() {
    std::free(data_);
    data_ = nullptr;
    size_ = 0;
  }
  void swap(ReallocArray& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
  }

 private:
  void setSize(size_t n) {
    if (n == size_) return;
    if (n == 0) {
      clear();
      return;
    }
    void* p = std::realloc(data_, n * sizeof(T));
    if (!p) throw std::bad_alloc();  // without exceptions (wasm) this aborts, as std::vector would
    data_ = static_cast<T*>(p);
    size_ = n;
  }

  T* data_ = nullptr;
  size_t size_ = 0;
};

}  // namespace rlod
