// The hierarchy's storage: one compact record per contraction.
//
// Contracting v kills exactly the triangles of v's star, (v, link[j], link[j+1]), and every triangle
// of every level dies in exactly one contraction or survives to the coarsest level. So the record
// "centre, link, and for each sector the contraction that made its triangle" holds every triangle of
// the hierarchy once, and the DAG with it: a triangle made by contraction c is covered by the sectors
// of c's record. Contractions are numbered 1, 2, ... in the order made (round by round); 0 stands for
// "an input triangle".
//
// Records are byte-coded (LEB128 varints: link vertices relative to the centre, makers relative to the
// record's own number), about 30 bytes per contraction on terrains instead of 16 bytes per triangle,
// and stored in blocks of at most 16 KiB so that the log never copies itself whole while it grows,
// and its blocks fit into the holes the build's shrinking arrays leave behind (1 MiB blocks went on
// top of the heap, where they were the build's peak in surface mode).
// A build that measures errors adds each sector triangle's error as a raw float (4 bytes a sector
// made by a contraction; an input triangle owns no removed vertex, its error is 0): what cuts
// through the hierarchy report (cuts.h).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/chunked_array.h"

namespace rlod {

struct ContractionRecord {
  uint32_t center = 0;
  bool closed = true;            // an interior vertex; false: a boundary vertex (its link is a path)
  std::vector<uint32_t> link;    // counter-clockwise
  std::vector<uint32_t> makers;  // per sector j (link.size() of them, or one fewer when open)
  // Per sector j, the vertical error its triangle carried (when the build measured errors; else
  // empty).
  std::vector<float> errors;

  int sectors() const { return static_cast<int>(makers.size()); }
  // Corners of sector j's triangle, counter-clockwise.
  void sector(int j, uint32_t corners[3]) const {
    corners[0] = center;
    corners[1] = link[j];
    corners[2] = link[j + 1 == static_cast<int>(link.size()) ? 0 : j + 1];
  }
};

class ContractionLog {
 public:
  // Appends the next record; returns its number, or 0 when the log has reached its 4 GiB limit.
  // `errors` (one per sector) is given for every record or for none.
  uint32_t append(uint32_t center, bool closed, const std::vector<uint32_t>& link, const uint32_t* makers,
                  const float* errors = nullptr);
  void read(uint32_t contraction, ContractionRecord& out) const;
  uint32_t size() const { return static_cast<uint32_t>(starts_.size()); }
  size_t memoryBytes() const;
  void clear();

 private:
  static constexpr uint32_t kBlockBits = 14;  // 16 KiB blocks
  std::vector<std::vector<uint8_t>> blocks_;  // block b holds virtual offsets [b, b + 1) << kBlockBits
  uint64_t end_ = 0;                          // virtual offset where the next record goes
  // Virtual offset of record c at starts_[c - 1]: in chunks of 1024 (4 KiB), so that they are never
  // copied while they grow (a vector reserved round by round was) and fit into small holes.
  ChunkedArray<uint32_t, 10> starts_;
  std::vector<uint8_t> scratch_;
  bool withErrors_ = false;  // set by the first record
};

}  // namespace rlod
