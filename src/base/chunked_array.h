// An array that grows a block at a time: appending never copies what is already stored, so a
// growing array never holds its old and new storage at once (the build's peak memory).
#pragma once
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>

namespace rlod {

template <typename T, size_t BlockBits = 14>  // 16384 elements a block by default
class ChunkedArray {
 public:
  static constexpr size_t kBlockBits = BlockBits;
  static constexpr size_t kBlock = size_t{1} << kBlockBits;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  void push_back(const T& value) {
    const size_t offset = size_ & (kBlock - 1);
    if (offset == 0 && size_ >= kBlock) blocks_.push_back(std::make_unique<T[]>(kBlock));
    // The first block starts small and doubles up to full size, so that a small hierarchy (a
    // terrain tile) does not hold a full block: only while it is small is it ever copied.
    if (size_ < kBlock && size_ == firstCapacity_) growFirstBlock();
    blocks_.back()[offset] = value;
    ++size_;
  }
  const T& operator[](size_t i) const { return blocks_[i >> kBlockBits][i & (kBlock - 1)]; }
  void clear() {
    blocks_.clear();
    size_ = 0;
    firstCapacity_ = 0;
  }
  size_t memoryBytes() const {
    const size_t full = blocks_.empty() ? 0 : blocks_.size() - 1;
    return (firstCapacity_ + full * kBlock) * sizeof(T) + blocks_.capacity() * sizeof(blocks_[0]);
  }

 private:
  void growFirstBlock() {
    const size_t capacity = firstCapacity_ == 0 ? std::min<size_t>(256, kBlock) : 2 * firstCapacity_;
    std::unique_ptr<T[]> grown = std::make_unique<T[]>(capacity);
    for (size_t i = 0; i < size_; ++i) grown[i] = blocks_[0][i];
    if (blocks_.empty())
      blocks_.push_back(std::move(grown));
    else
      blocks_[0] = std::move(grown);
    firstCapacity_ = capacity;
  }

  std::vector<std::unique_ptr<T[]>> blocks_;
  size_t size_ = 0;
  size_t firstCapacity_ = 0;  // of blocks_[0]: 256, 512, ... up to kBlock
};

}  // namespace rlod
