// An array that grows a block at a time: appending never copies what is already stored, so a
// growing array never holds its old and new storage at once (the build's peak memory).
#pragma once
#include <cstddef>
#include <memory>
#include <vector>

namespace rlod {

template <typename T>
class ChunkedArray {
 public:
  static constexpr size_t kBlockBits = 14;  // 16384 elements a block
  static constexpr size_t kBlock = size_t{1} << kBlockBits;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void push_back(const T& value) {
    if ((size_ & (kBlock - 1)) == 0) blocks_.push_back(std::make_unique<T[]>(kBlock));
    blocks_.back()[size_ & (kBlock - 1)] = value;
    ++size_;
  }
  const T& operator[](size_t i) const { return blocks_[i >> kBlockBits][i & (kBlock - 1)]; }
  void clear() {
    blocks_.clear();
    size_ = 0;
  }
  size_t memoryBytes() const { return blocks_.size() * kBlock * sizeof(T) + blocks_.capacity() * sizeof(blocks_[0]); }

 private:
  std::vector<std::unique_ptr<T[]>> blocks_;
  size_t size_ = 0;
};

}  // namespace rlod
