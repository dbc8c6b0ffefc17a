// What the bindings (wasm/bindings.cpp, wasm/region_bindings.cpp) share: blocks the wrapper hands
// over, positions split into what the core keeps, results copied out to JavaScript.
#pragma once
#include <emscripten/val.h>

#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "restricted_lod_internal.h"

namespace bindings {

using emscripten::val;

// A malloc'd block handed over by the wrapper, freed when this goes out of scope (or earlier), or
// passed on: the hierarchy keeps the index block as level 0 without copying it.
class HandedOver {
 public:
  explicit HandedOver(uintptr_t pointer) : p_(reinterpret_cast<void*>(pointer)) {}
  HandedOver(const HandedOver&) = delete;
  HandedOver& operator=(const HandedOver&) = delete;
  ~HandedOver() { free(); }
  template <typename T>
  const T* as() const {
    return static_cast<const T*>(p_);
  }
  bool isNull() const { return p_ == nullptr; }
  void free() {
    std::free(p_);
    p_ = nullptr;
  }
  // Ownership passes on (to a ReallocArray::adopt).
  template <typename T>
  T* release() {
    T* p = static_cast<T*>(p_);
    p_ = nullptr;
    return p;
  }

 private:
  void* p_;
};

// The wrapper hands positions over as the caller passed them, one bulk copy (a JavaScript loop that
// split them was slow whenever its code was cold, e.g. after a garbage collection); they are split
// here into what the core keeps, x, y pairs and (stride 3) heights, in place: the heights go to an
// array of their own, then the pairs move down and the block shrinks to them.
template <typename T>
rlod::Coordinates adoptCoordinates(HandedOver& block, int stride, uint32_t vertexCount) {
  const size_t n = vertexCount;
  T* p = block.release<T>();
  rlod::ReallocArray<T> heights;
  if (stride == 3) {
    heights.resize(n);
    for (size_t v = 0; v < n; ++v) heights[v] = p[3 * v + 2];
    for (size_t v = 0; v < n; ++v) {  // reads stay ahead of writes: 2v + 1 < 3v + 1
      p[2 * v] = p[3 * v];
      p[2 * v + 1] = p[3 * v + 1];
    }
  }
  rlod::ReallocArray<T> xy = rlod::ReallocArray<T>::adopt(p, static_cast<size_t>(stride) * n);
  xy.resize(2 * n);
  return rlod::Coordinates::adopt(std::move(xy), std::move(heights));
}

inline rlod::Coordinates adoptPositions(HandedOver& positions, int stride, uint32_t vertexCount, bool isDouble) {
  return isDouble ? adoptCoordinates<double>(positions, stride, vertexCount)
                  : adoptCoordinates<float>(positions, stride, vertexCount);
}

inline std::vector<uint32_t> readIds(const HandedOver& ids, size_t count) {
  const uint32_t* p = ids.as<uint32_t>();
  return std::vector<uint32_t>(p, p + count);
}

template <typename T>
val copyToJs(const char* type, const std::vector<T>& data) {
  return val::global(type).new_(emscripten::typed_memory_view(data.size(), data.data()));
}

inline val uint32Array(const std::vector<uint32_t>& data) { return copyToJs("Uint32Array", data); }

inline std::string messageOf(const rlod::Status& s) { return s.ok ? std::string() : s.message; }

// A build's input from the blocks the wrapper handed over (each freed, or kept by the input).
inline rlod::HierarchyInput inputOf(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble,
                                    uintptr_t indices, uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount,
                                    uintptr_t pinnedEdges, uint32_t pinnedEdgeCount) {
  HandedOver p(positions), i(indices), pins(pinned), edges(pinnedEdges);
  rlod::HierarchyInput input;
  input.coordinates = adoptPositions(p, stride, vertexCount, isDouble);
  input.indices = rlod::ReallocArray<uint32_t>::adopt(i.release<uint32_t>(), 3 * static_cast<size_t>(triangleCount));
  input.pinned = readIds(pins, pinnedCount);
  input.pinnedEdges = readIds(edges, 2 * static_cast<size_t>(pinnedEdgeCount));
  return input;
}

// onProgress(round, vertexCount) from JavaScript (null or undefined: none); it returns false to cancel.
inline rlod::Progress progressOf(const val& onProgress) {
  if (onProgress.isNull() || onProgress.isUndefined()) return {};
  return [onProgress](int round, uint32_t vertices) { return onProgress(round, vertices).as<bool>(); };
}

}  // namespace bindings
