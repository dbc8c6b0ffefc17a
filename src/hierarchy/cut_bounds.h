// What cuts (cuts.h) need of each contraction, recorded as the build goes: the largest error of a
// triangle it or any contraction it depends on made, and a box holding every such triangle, in
// steps of a grid over the input's bounding box. Both are made by max and min alone, so they never
// shrink along dependencies, exactly: a distance to a box computed in floating point never grows
// along them either (cuts.h relies on it).
#pragma once
#include <cstdint>
#include <vector>

#include "base/chunked_array.h"
#include "base/coordinates.h"
#include "mesh/star.h"
#include "mesh/triangulation.h"

namespace rlod {

struct CutBound {
  float error;  // rounded up
  uint16_t lo[3], hi[3];
};

// The grid boxes are measured in: coordinate i of step q is origin[i] + q * step[i].
struct CutGrid {
  double origin[3] = {0, 0, 0}, step[3] = {1, 1, 1};
  uint16_t below(int i, double v) const;  // the last step at or below v
  uint16_t above(int i, double v) const;  // the first step at or above v
  double at(int i, uint16_t q) const { return origin[i] + q * step[i]; }
  // 65535 steps over the bounding box of t's live vertices on each axis (a flat axis gets step 1).
  static CutGrid over(const Triangulation& t);
};

class CutBounds {
 public:
  // Bounds measured on the grid over the input `t`.
  explicit CutBounds(const Triangulation& t) : grid_(CutGrid::over(t)) {}
  CutBounds() = default;

  // The next contraction's bound: its new triangles' largest error, and the box of its star, grown
  // to hold those of the contractions that made its star's triangles (`makers`, 0 for an input
  // triangle).
  void record(const Coordinates& xyz, uint32_t center, const std::vector<uint32_t>& link, double error,
              const std::vector<uint32_t>& makers);
  // The error each coarsest-level triangle carries, in the order the hierarchy lists them.
  void keepCoarsest(float error) { coarsestErrors_.push_back(error); }

  // Contraction c's bound (c >= 1), and its error alone: errors and boxes are kept apart, so that a
  // cut by error reads 4 bytes a contraction, not 16.
  CutBound bound(uint32_t c) const {
    const Box& box = boxes_[c - 1];
    CutBound b;
    b.error = errors_[c - 1];
    for (int i = 0; i < 3; ++i) b.lo[i] = box.lo[i], b.hi[i] = box.hi[i];
    return b;
  }
  float error(uint32_t c) const { return errors_[c - 1]; }
  const CutGrid& grid() const { return grid_; }
  const std::vector<float>& coarsestErrors() const { return coarsestErrors_; }
  size_t memoryBytes() const {
    return errors_.memoryBytes() + boxes_.memoryBytes() + coarsestErrors_.capacity() * sizeof(float);
  }

 private:
  struct Box {
    uint16_t lo[3], hi[3];
  };
  CutGrid grid_;
  ChunkedArray<float> errors_;  // per contraction c, at [c - 1]
  ChunkedArray<Box> boxes_;
  std::vector<float> coarsestErrors_;
};

}  // namespace rlod
