// The star of a vertex: its incident triangles and its link polygon, in counter-clockwise order.
//
// Everything a contraction does happens inside the star (docs/DESIGN.md, fact 3): it replaces the star's
// triangles by a triangulation of the link polygon without the centre. Link positions (indices into
// `link`) are the common language of the planner, the triangulation and the hierarchy recorder.
#pragma once
#include <cstdint>
#include <vector>

namespace rlod {

struct Star {
  uint32_t center = 0;
  // Interior vertex: the link is a closed cycle link[0..L-1] and slots.size() == L.
  // Boundary vertex: the link is a path link[0..L-1] from the head of the centre's outgoing boundary
  // edge round to the tail of its incoming one, and slots.size() == L - 1. The polygon is closed by
  // the boundary edge link[L-1] -> link[0] that replaces the two boundary edges at the centre.
  bool closed = true;
  std::vector<uint32_t> link;
  // slots[j] is the triangle (center, link[j], link[j+1]).
  std::vector<int32_t> slots;
  // outer[j] is the half-edge on the far side of polygon edge link[j] -> link[j+1] (-1 on the domain
  // boundary); outer.size() == L, and for an open star outer[L-1] == -1.
  std::vector<int32_t> outer;

  int size() const { return static_cast<int>(link.size()); }
  int next(int position) const { return position + 1 == size() ? 0 : position + 1; }
};

}  // namespace rlod
