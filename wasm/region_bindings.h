// The bindings of a build in workers (wasm/async-build.js): the coordinator in the caller's
// instance, and a region in each worker's. Marshalling only: every decision is in the core
// (src/build/regions/async_build.h, src/build/regions/region_session.h).
#pragma once
#include <emscripten/val.h>

#include <memory>
#include <string>

#include "restricted_lod_internal.h"

// Large results stay in the handle until the wrapper has copied them out of the heap with a slice
// (embind's typed-array constructor copies a few megabytes in tens of milliseconds): they are
// handed out as { pointer, length } and dropped by the next call that makes such results.
class Outbox {
 public:
  emscripten::val put(std::vector<uint8_t> bytes);
  emscripten::val put(std::vector<uint32_t> words);
  void clear() { held_.clear(), words_.clear(); }

 private:
  std::vector<std::vector<uint8_t>> held_;
  std::vector<std::vector<uint32_t>> words_;
};

class AsyncBuildHandle {
 public:
  std::string start(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble, uintptr_t indices,
                    uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount, uintptr_t pinnedEdges,
                    uint32_t pinnedEdgeCount, const rlod::Options& options);
  bool isSurface() const { return build_.isSurface(); }
  uint32_t vertexCount() const { return build_.vertexCount(); }
  int levelCount() const { return build_.levelCount(); }
  bool regionsPay() const { return build_.regionsPay(); }
  bool tooFew(uint32_t chosen) const { return build_.tooFew(chosen); }
  bool phaseOver(uint32_t locked) const { return build_.phaseOver(locked); }
  emscripten::val nextRound();
  emscripten::val partition(int regions, int parity);
  void beginChoice(emscripten::val histograms);
  emscripten::val nextBound(emscripten::val admitted);
  double appendRecords(uintptr_t words, uint32_t wordCount, uint32_t recordCount);
  emscripten::val endRound(uint32_t removed, emscripten::val steps, uint32_t triangles, double maxError,
                           emscripten::val onProgress);
  std::string addParts(uintptr_t bytes, uint32_t size);
  // The rounds left, in this instance; the hierarchy into `out` (HierarchyHandle::finishAsync).
  rlod::Status finish(const rlod::Progress& progress, rlod::Hierarchy& out) { return build_.finish(progress, out); }

 private:
  rlod::AsyncBuild build_;
  rlod::RoundPlan plan_;
  Outbox outbox_;
};

class RegionSessionHandle {
 public:
  RegionSessionHandle(bool surface, const rlod::Options& options) : session_(rlod::RegionSession::create(surface, options)) {}
  std::string build(uintptr_t bytes, uint32_t size);
  emscripten::val prepare(const rlod::Options& options, double fewest, uint32_t levelVertexCount);
  uint32_t admit(double bound, uint32_t most) { return session_->admit(bound, most); }
  emscripten::val contract();
  void assignNumbers(uint32_t first) { session_->assignNumbers(first); }
  emscripten::val exportParts();

 private:
  std::unique_ptr<rlod::RegionSession> session_;
  Outbox outbox_;
};
