// The bindings of a build in workers (wasm/async-build.js): the coordinator in the caller's
// instance, and a region in each worker's. Marshalling only: every decision is in the core
// (src/build/regions/coordinator.h, src/build/regions/region_session.h).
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

// The coordinator of a build in workers (src/build/regions/coordinator.h): wasm/async-build.js asks
// it for each step, carries the step to the workers and hands their answers back.
class AsyncBuildHandle {
 public:
  std::string start(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble, uintptr_t indices,
                    uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount, uintptr_t pinnedEdges,
                    uint32_t pinnedEdgeCount, const rlod::Options& options, int workers);
  bool isSurface() const { return coordinator_.isSurface(); }
  // { kind: 'build' | 'prepare' | 'admit' | 'contract' | 'export' | 'finish', ... } (RegionStep).
  emscripten::val next();
  void tookBuilt() { coordinator_.tookBuilt(); }
  void tookHistograms(emscripten::val histograms);
  void tookAdmitted(emscripten::val admitted);
  std::string tookRound(uintptr_t words, uint32_t wordCount, uint32_t recordCount, uint32_t removed,
                        emscripten::val steps, uint32_t triangles, double maxError);
  // '' when the build goes on, 'cancelled' when onProgress or the signal stopped it.
  std::string endRound(emscripten::val onProgress);
  std::string tookParts(uintptr_t bytes, uint32_t size);
  // The rounds left, in this instance; the hierarchy into `out` (HierarchyHandle::finishAsync).
  rlod::Status finish(const rlod::Progress& progress, rlod::Hierarchy& out) {
    return coordinator_.finish(progress, out);
  }

 private:
  rlod::Coordinator coordinator_;
  Outbox outbox_;
};

class RegionSessionHandle {
 public:
  RegionSessionHandle(bool surface, const rlod::Options& options)
      : session_(rlod::RegionSession::create(surface, options)) {}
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
