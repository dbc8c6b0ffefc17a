// libFuzzer target: arbitrary bytes as a whole build's input -- positions (float or double, stride 2
// or 3), indices, pins, pinned edges and options -- through rlod::buildHierarchy. The build must
// return an ok Status or an error Status (and then leave the hierarchy empty), never crash, leak or
// hit undefined behaviour; an ok hierarchy must pass every check of fuzz_common.h.
//
// Input layout (reads past the end give zeros; see tests/fuzz/make-corpus.mjs for the seeds):
//   byte    flags: 1 double, 2 stride 3, 4 quantized coordinates, 8 quantized indices,
//                  16 pinned edges picked from triangles, 32 clockwise (reverse each triangle)
//   byte    vertex count, byte triangle count, byte pin count, byte pinned edge count
//   bytes   options (fuzz_common.h readOptions)
//   byte    coordinate scale (quantized coordinates: value = int8 * scale + offset)
//   ...     coordinates: quantized, one int8 each (x, y, and z for stride 3); else raw float/double
//   ...     indices: quantized, one byte each; else raw uint32
//   ...     pins: quantized, one byte each; else raw uint32
//   ...     pinned edges: from triangles, two bytes (triangle, edge) each; else raw uint32 pairs
//   ...     locate queries and cut parameters
#include <cmath>
#include <cstdint>
#include <vector>

#include "fuzz_common.h"

using namespace rlod;
using rlod::fuzz::Bytes;

namespace {

// Scales of quantized coordinates: small integers, binary and decimal extremes, and offsets that
// leave few bits for the grid.
struct Scale {
  double factor, offset;
};
constexpr Scale kScales[] = {{1, 0},         {0.5, 0},     {0x1p-100, 0}, {0x1p100, 0}, {1e-30, 0},
                             {1e30, 0},      {0.1, 0},     {1, 1e6},      {1, 1e15},    {1e-3, 0.7},
                             {0x1p-1000, 0}, {0x1p900, 0}, {3.7, -11},    {1e-300, 0},  {1, 1e30}};

template <typename T>
HierarchyInput readInput(Bytes& in, uint8_t flags, uint32_t n, uint32_t triangles, uint32_t pins, uint32_t edges,
                         int stride, fuzz::Expected& e) {
  std::vector<T> positions(static_cast<size_t>(n) * stride);
  const Scale scale = kScales[in.choice(sizeof kScales / sizeof *kScales)];
  for (T& value : positions) {
    if (flags & 4)
      value = static_cast<T>(in.read<int8_t>() * scale.factor + scale.offset);
    else
      value = in.read<T>();
  }
  std::vector<uint32_t> indices(3 * static_cast<size_t>(triangles));
  for (uint32_t& id : indices) id = (flags & 8) ? in.byte() : in.read<uint32_t>();
  if (flags & 32)
    for (size_t t = 0; t < indices.size(); t += 3) std::swap(indices[t + 1], indices[t + 2]);
  std::vector<uint32_t> pinned(pins);
  for (uint32_t& id : pinned) id = (flags & 8) ? in.byte() : in.read<uint32_t>();
  std::vector<uint32_t> pinnedEdges;
  for (uint32_t k = 0; k < edges; ++k) {
    if ((flags & 16) && triangles) {
      const uint32_t t = in.byte() % triangles, i = in.byte() % 3;
      pinnedEdges.push_back(indices[3 * t + i]);
      pinnedEdges.push_back(indices[3 * t + (i + 1) % 3]);
    } else {
      pinnedEdges.push_back(in.read<uint32_t>());
      pinnedEdges.push_back(in.read<uint32_t>());
    }
  }
  e.xy.resize(2 * static_cast<size_t>(n));
  for (uint32_t v = 0; v < n; ++v) {
    e.xy[2 * v] = positions[static_cast<size_t>(v) * stride];
    e.xy[2 * v + 1] = positions[static_cast<size_t>(v) * stride + 1];
  }
  e.level0 = indices;
  e.pinned = pinned;
  e.pinnedEdges = pinnedEdges;
  return HierarchyInput::fromBuffers(positions.data(), n, stride, indices.data(), triangles, pinned.data(), pins,
                                     pinnedEdges.data(), edges);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  const uint8_t flags = in.byte();
  const uint32_t n = in.byte(), triangles = in.byte(), pins = in.byte() % 16, edges = in.byte() % 16;
  const Options options = fuzz::readOptions(in);
  const int stride = (flags & 2) ? 3 : 2;
  fuzz::Expected e;
  e.keepBoundary = options.keepBoundary;
  HierarchyInput input = (flags & 1) ? readInput<double>(in, flags, n, triangles, pins, edges, stride, e)
                                     : readInput<float>(in, flags, n, triangles, pins, edges, stride, e);
  Hierarchy h;
  const Status status = buildHierarchy(std::move(input), options, h);
  if (!status.ok) {
    FUZZ_CHECK(!status.message.empty(), "an error without a message");
    FUZZ_CHECK(h.levelCount() == 0, "a failed build left levels behind: " + status.message);
    return 0;
  }
  if (h.isSurface()) return fuzz::checkSurfaceHierarchy(h, e), 0;
  // Level 0 is the input, each triangle as given or, for an all-clockwise input, reversed.
  std::vector<uint32_t> level0;
  h.level(0, level0);
  FUZZ_CHECK(level0.size() == e.level0.size(), "level 0 has the wrong size");
  for (size_t t = 0; t < level0.size(); t += 3) {
    const uint32_t* a = &level0[t];
    const uint32_t* b = &e.level0[t];
    const bool same = a[0] == b[0] && a[1] == b[1] && a[2] == b[2];
    const bool reversed = a[0] == b[0] && a[1] == b[2] && a[2] == b[1];
    FUZZ_CHECK(same || reversed, "level 0 triangle " + std::to_string(t / 3) + " is not the input's");
  }
  e.level0 = level0;
  fuzz::checkHierarchy(h, e, in);
  return 0;
}
