#include "hierarchy/contraction_log.h"

#include <algorithm>
#include <cstring>

namespace rlod {

namespace {

uint8_t* putVarint(uint8_t* out, uint64_t value) {
  while (value >= 0x80) {
    *out++ = static_cast<uint8_t>(value | 0x80);
    value >>= 7;
  }
  *out++ = static_cast<uint8_t>(value);
  return out;
}

uint64_t getVarint(const uint8_t*& p) {
  if (*p < 0x80) return *p++;  // most values of a record fit in one byte
  uint64_t value = 0;
  for (int shift = 0;; shift += 7) {
    const uint8_t byte = *p++;
    value |= static_cast<uint64_t>(byte & 0x7F) << shift;
    if (byte < 0x80) return value;
  }
}

// Zigzag: small differences of either sign become small unsigned numbers (33 bits at most here).
uint64_t zigzag(int64_t d) { return static_cast<uint64_t>(d >= 0 ? 2 * d : -2 * d - 1); }
int64_t unzigzag(uint64_t z) { return (z & 1) ? -static_cast<int64_t>(z >> 1) - 1 : static_cast<int64_t>(z >> 1); }

}  // namespace

uint32_t ContractionLog::append(uint32_t center, bool closed, const std::vector<uint32_t>& link, const uint32_t* makers,
                                const float* errors) {
  const uint32_t number = size() + 1;
  if (number == 1) withErrors_ = errors != nullptr;
  const size_t degree = link.size();
  const size_t sectors = closed ? degree : degree - 1;
  // At most 5 bytes per value (the zigzagged link differences 5 too: 33 bits): centre, header,
  // link, makers; then 4 bytes per error.
  if (scratch_.size() < 5 * (2 + degree + sectors) + 4 * sectors)
    scratch_.resize(5 * (2 + degree + sectors) + 4 * sectors);
  uint8_t* out = scratch_.data();
  out = putVarint(out, center);
  out = putVarint(out, static_cast<uint64_t>(degree) << 1 | (closed ? 1 : 0));
  for (uint32_t u : link) out = putVarint(out, zigzag(static_cast<int64_t>(u) - center));
  for (size_t j = 0; j < sectors; ++j) out = putVarint(out, makers[j] == 0 ? 0 : number - makers[j]);
  if (withErrors_)
    for (size_t j = 0; j < sectors; ++j)
      if (makers[j] != 0) {
        std::memcpy(out, &errors[j], 4);
        out += 4;
      }
  const size_t size = static_cast<size_t>(out - scratch_.data());

  // A record never straddles two blocks; one larger than a block (a huge degree) gets a block of its
  // own that spans several block numbers. Blocks start small and double up to the full size, so that
  // many small hierarchies (terrain tiles) do not each hold a full block.
  const uint64_t blockSize = uint64_t{1} << kBlockBits;
  auto blockEnd = [&](uint64_t offset) { return (offset + blockSize - 1) & ~(blockSize - 1); };
  uint64_t at = end_;
  if ((at & (blockSize - 1)) + size > blockSize) at = blockEnd(at);
  const uint64_t spans = (size + blockSize - 1) / blockSize;
  if (at + size > (uint64_t{1} << 32)) return 0;
  if ((at >> kBlockBits) >= blocks_.size()) {
    blocks_.resize((at >> kBlockBits) + spans);
    blocks_[at >> kBlockBits].reserve(spans > 1 ? size : at == 0 ? 4096 : blockSize);
  }
  std::vector<uint8_t>& block = blocks_[at >> kBlockBits];
  if (block.size() + size > block.capacity())
    block.reserve(std::min<size_t>(blockSize, std::max(2 * block.capacity(), block.size() + size)));
  block.insert(block.end(), scratch_.data(), scratch_.data() + size);
  starts_.push_back(static_cast<uint32_t>(at));
  end_ = spans > 1 ? blockEnd(at + size) : at + size;
  return number;
}

void ContractionLog::read(uint32_t contraction, ContractionRecord& out) const {
  const uint32_t at = starts_[contraction - 1];
  const uint8_t* p = blocks_[at >> kBlockBits].data() + (at & ((1u << kBlockBits) - 1));
  out.center = static_cast<uint32_t>(getVarint(p));
  const uint64_t header = getVarint(p);
  out.closed = (header & 1) != 0;
  const uint32_t degree = static_cast<uint32_t>(header >> 1);
  out.link.resize(degree);
  for (uint32_t j = 0; j < degree; ++j) out.link[j] = static_cast<uint32_t>(out.center + unzigzag(getVarint(p)));
  out.makers.resize(out.closed ? degree : degree - 1);
  for (uint32_t& m : out.makers) {
    const uint32_t d = static_cast<uint32_t>(getVarint(p));
    m = d == 0 ? 0 : contraction - d;
  }
  out.errors.resize(withErrors_ ? out.makers.size() : 0);
  if (withErrors_)
    for (size_t j = 0; j < out.makers.size(); ++j) {
      if (out.makers[j] == 0) {
        out.errors[j] = 0.0f;  // an input triangle owns no removed vertex
        continue;
      }
      std::memcpy(&out.errors[j], p, 4);
      p += 4;
    }
}

size_t ContractionLog::memoryBytes() const {
  size_t bytes = starts_.memoryBytes() + blocks_.capacity() * sizeof(blocks_[0]);
  for (const auto& b : blocks_) bytes += b.capacity();
  return bytes;
}

void ContractionLog::clear() {
  withErrors_ = false;
  blocks_.clear();
  end_ = 0;
  starts_.clear();
}

}  // namespace rlod
