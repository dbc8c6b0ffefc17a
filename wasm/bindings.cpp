// embind bindings: marshalling only. Every decision and default lives in the core (src/).
//
// Arrays arrive as pointers into the wasm heap. The wrapper (wasm/api.js) copies each typed array
// into a malloc'd block and hands it over: the binding frees every pointer it is given as soon as
// it has read it, or passes it on to the core, which keeps positions and the index buffer without
// a copy (so a build never holds the caller's copy and its own at once). Results leave as
// fresh JS typed arrays (copies, valid after later calls and memory growth). Errors are returned as
// strings for the wrapper to throw: the module has no C++ exceptions and must stay usable.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "binding_support.h"
#include "region_bindings.h"
#include "restricted_lod_internal.h"

using emscripten::val;

namespace {

using namespace bindings;

// Options fields that JavaScript spells differently from C++: enums as their names, "no limit" as
// Infinity.
std::string getPriority(const rlod::Options& o) { return rlod::priorityName(o.priority); }
void setPriority(rlod::Options& o, std::string name) { rlod::parsePriority(name, o.priority); }
std::string getMode(const rlod::Options& o) { return rlod::modeName(o.mode); }
void setMode(rlod::Options& o, std::string name) { rlod::parseMode(name, o.mode); }
double getMaxLevels(const rlod::Options& o) {
  return o.maxLevels == rlod::Options::kUnlimited ? std::numeric_limits<double>::infinity() : o.maxLevels;
}
void setMaxLevels(rlod::Options& o, double levels) {
  o.maxLevels = std::isinf(levels) ? rlod::Options::kUnlimited : static_cast<uint32_t>(levels);
}

rlod::Options defaultOptions() { return {}; }
std::string checkOptions(const rlod::Options& o) { return messageOf(rlod::checkOptions(o)); }
// The allowed names of each enum option, for the wrapper's messages.
val optionChoices() {
  val choices = val::object();
  val priority = val::array();
  for (const std::string& name : rlod::priorityNames()) priority.call<void>("push", name);
  choices.set("priority", priority);
  val mode = val::array();
  for (const std::string& name : rlod::modeNames()) mode.call<void>("push", name);
  choices.set("mode", mode);
  return choices;
}

class TriangulationHandle {
 public:
  std::string build(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble, uintptr_t indices,
                    uint32_t triangleCount, bool keepBoundary) {
    keepBoundary_ = keepBoundary;
    HandedOver p(positions), i(indices);
    return messageOf(t_.build(adoptPositions(p, stride, vertexCount, isDouble), i.as<uint32_t>(), triangleCount));
  }

  uint32_t inputVertexCount() const { return t_.inputVertexCount(); }
  uint32_t vertexCount() const { return t_.vertexCount(); }
  uint32_t triangleCount() const { return t_.triangleCount(); }
  int degree(uint32_t v) const { return t_.degree(v); }
  bool isBoundary(uint32_t v) const { return t_.isBoundary(v); }

  val indices() const {
    std::vector<uint32_t> out;
    t_.indices(out);
    return uint32Array(out);
  }

  val link(uint32_t v) const {
    std::vector<uint32_t> out;
    if (t_.isAlive(v)) {
      rlod::Star star;
      t_.star(v, star);
      out = star.link;
    }
    return uint32Array(out);
  }

  val oneStepTargets(uint32_t v) {
    std::vector<uint32_t> out;
    rlod::ContractionRules rules = rlod::ContractionRules::unlimited(keepBoundary_);
    rules.maxSteps = 1;
    if (contractor_.plan(t_, v, rules) == rlod::Immovable::kMovable) {
      std::vector<int32_t> positions;
      planner_.oneStepTargets(t_.coordinates(), contractor_.star(), positions);
      for (int32_t p : positions) out.push_back(contractor_.star().link[p]);
    }
    return uint32Array(out);
  }

  val contractibility(uint32_t v) {
    if (contractor_.plan(t_, v, rlod::ContractionRules::unlimited(keepBoundary_)) != rlod::Immovable::kMovable)
      return val::null();
    const rlod::ContractionPlan& plan = contractor_.plan();
    val result = val::object();
    result.set("k", plan.k);
    result.set("target", contractor_.star().link[plan.target]);
    result.set("flips", static_cast<int>(plan.flipped.size()));
    val flipped = val::array();
    for (int32_t p : plan.flipped) flipped.call<void>("push", contractor_.star().link[p]);
    result.set("flipped", flipped);
    return result;
  }

  // {k, target, flips} or a string naming why v cannot be contracted.
  val contract(uint32_t v) {
    const rlod::Immovable why = contractor_.plan(t_, v, rlod::ContractionRules::unlimited(keepBoundary_));
    if (why != rlod::Immovable::kMovable) return val(rlod::immovableReason(v, why));
    val result = val::object();
    result.set("k", contractor_.plan().k);
    result.set("flips", static_cast<int>(contractor_.plan().flipped.size()));
    result.set("target", contractor_.apply(t_, nullptr));
    return result;
  }

  bool flip(uint32_t a, uint32_t b) { return t_.flip(a, b); }

  std::string pin(uintptr_t ids, uint32_t count) {
    HandedOver p(ids);
    return messageOf(t_.pin(p.as<uint32_t>(), count));
  }

  std::string pinEdges(uintptr_t pairs, uint32_t pairCount) {
    HandedOver p(pairs);
    return messageOf(t_.pinEdges(p.as<uint32_t>(), pairCount));
  }

  // One round with the options' maxDegree and maxSteps, in vertex order, the boundary as built.
  val round(rlod::Options options) {
    options.keepBoundary = keepBoundary_;
    options.priority = rlod::Priority::kIndex;
    rlod::TriangulationRounds rounds(t_);
    std::vector<rlod::Contraction> done;
    rounds.select(options);
    rounds.contract(done);
    std::vector<uint32_t> contracted, targets, steps;
    for (const rlod::Contraction& c : done) {
      contracted.push_back(c.vertex);
      targets.push_back(c.target);
      steps.push_back(static_cast<uint32_t>(c.k));
    }
    val result = val::object();
    result.set("contracted", uint32Array(contracted));
    result.set("targets", uint32Array(targets));
    result.set("steps", uint32Array(steps));
    return result;
  }

  val validate() const {
    const rlod::Status s = t_.validate();
    val result = val::object();
    result.set("ok", s.ok);
    result.set("message", s.ok ? std::string("valid") : s.message);
    return result;
  }

 private:
  rlod::Triangulation t_;
  bool keepBoundary_ = false;
  rlod::Contractor contractor_;
  rlod::ContractionPlanner planner_;
};

// A cut as JavaScript receives it: where its index buffer lies in the heap (the wrapper copies it
// out with a slice of the heap, much faster than embind's typed-array constructor), counts, error.
val cutToJs(const std::vector<uint32_t>& indices, uint32_t vertexCount, double maxError) {
  val result = val::object();
  result.set("pointer", static_cast<double>(reinterpret_cast<uintptr_t>(indices.data())));
  result.set("length", static_cast<double>(indices.size()));
  result.set("triangleCount", static_cast<uint32_t>(indices.size() / 3));
  result.set("vertexCount", vertexCount);
  result.set("maxError", maxError);
  return result;
}

class HierarchyHandle {
 public:
  // Returns "" or the error message; "cancelled" when onProgress returned false.
  std::string build(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble, uintptr_t indices,
                    uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount, uintptr_t pinnedEdges,
                    uint32_t pinnedEdgeCount, const rlod::Options& options, val onProgress) {
    rlod::HierarchyInput input = inputOf(positions, stride, vertexCount, isDouble, indices, triangleCount, pinned,
                                         pinnedCount, pinnedEdges, pinnedEdgeCount);
    const rlod::Status status = rlod::buildHierarchy(std::move(input), options, h_, progressOf(onProgress));
    return status.cancelled ? std::string("cancelled") : messageOf(status);
  }

  int levelCount() const { return h_.levelCount(); }
  int levelForError(double e) const { return h_.levelForError(e); }
  int levelForTriangles(double n) const { return h_.levelForTriangles(n < 0 ? 0 : static_cast<uint64_t>(n)); }
  uint32_t levelVertexCount(int level) const { return h_.levelVertexCount(level); }
  uint32_t levelTriangleCount(int level) const { return h_.levelTriangleCount(level); }

  // Written into the JS array a chunk at a time, so that reading a large level does not first build
  // a second copy of it in the wasm heap.
  val levelIndices(int level) const {
    const size_t length = 3 * static_cast<size_t>(h_.levelTriangleCount(level));
    val out = val::global("Uint32Array").new_(length);
    constexpr size_t kChunk = 3 * 16384;
    std::vector<uint32_t> chunk;
    chunk.reserve(kChunk);
    size_t written = 0;
    auto flush = [&]() {
      out.call<void>("set", emscripten::typed_memory_view(chunk.size(), chunk.data()), written);
      written += chunk.size();
      chunk.clear();
    };
    h_.forEachTriangle(level, [&](uint32_t a, uint32_t b, uint32_t c) {
      chunk.insert(chunk.end(), {a, b, c});
      if (chunk.size() >= kChunk) flush();
    });
    if (!chunk.empty()) flush();
    return out;
  }

  val locate(double x, double y, int level) const {
    std::vector<uint32_t> corners(3);
    if (!h_.locate(x, y, level, corners.data())) return val::null();
    return uint32Array(corners);
  }

  val stats() const {
    val result = val::object();
    result.set("buildMs", h_.buildMs());
    result.set("dagNodes", static_cast<double>(h_.nodeCount()));
    result.set("memoryBytes", static_cast<double>(h_.memoryBytes()));
    result.set("mode", std::string(h_.isSurface() ? "surface" : "planar"));
    if (h_.isSurface()) {
      const rlod::SurfaceRepairs& r = h_.repairs();
      val repairs = val::object();
      repairs.set("droppedTriangles", r.droppedTriangles);
      repairs.set("repeatedTriangles", r.repeatedTriangles);
      repairs.set("zeroAreaTriangles", r.zeroAreaTriangles);
      repairs.set("cutEdges", r.cutEdges);
      repairs.set("splitVertices", r.splitVertices);
      result.set("repairs", repairs);
    }
    val rounds = val::array();
    for (const rlod::RoundStats& r : h_.rounds()) {
      val round = val::object();
      round.set("removed", r.removed);
      val steps = val::object();
      for (size_t k = 1; k < r.steps.size(); ++k)
        if (r.steps[k]) steps.set(std::to_string(k), r.steps[k]);
      round.set("steps", steps);
      rounds.call<void>("push", round);
    }
    result.set("rounds", rounds);
    return result;
  }

  // The DAG's parent links, counted from the log: the wrapper asks only when stats.dagEdges is read.
  double dagEdges() const { return static_cast<double>(h_.edgeCount()); }

  // Per-level maximum vertical error: measured by the build under priority 'error', else a walk
  // through the DAG, so the wrapper asks for it only when it is read.
  val maxErrors() const { return copyToJs("Float64Array", h_.levelMaxErrors()); }

  // Cuts need the errors a build with priority 'error' carries.
  bool supportsCuts() const { return h_.supportsCuts(); }
  bool isSurface() const { return h_.isSurface(); }
  val extractByError(double maxError) const { return extract(rlod::CutCriterion::byError(maxError)); }
  val extractByView(double x, double y, double z, double fovY, double viewportHeight, double pixelError) const {
    const double eye[3] = {x, y, z};
    return extract(rlod::CutCriterion::byView(eye, fovY, viewportHeight, pixelError));
  }
  const rlod::Hierarchy& hierarchy() const { return h_; }

  // The end of a build in workers: its last rounds run here, into this handle's hierarchy.
  std::string finishAsync(AsyncBuildHandle& build, val onProgress) {
    const rlod::Status status = build.finish(progressOf(onProgress), h_);
    return status.cancelled ? std::string("cancelled") : messageOf(status);
  }

 private:
  // The cut stays here until the next extract, for the wrapper to copy its indices out.
  val extract(const rlod::CutCriterion& criterion) const {
    rlod::extractCut(h_, criterion, lastCut_);
    return cutToJs(lastCut_.indices, lastCut_.vertexCount, lastCut_.maxError);
  }

  rlod::Hierarchy h_;
  mutable rlod::Cut lastCut_;
};

// An incremental cut over a hierarchy handle, which the wrapper keeps alive as long as the cut.
class CutHandle {
 public:
  explicit CutHandle(const HierarchyHandle& h) : cut_(h.hierarchy()) {}
  val updateByView(double x, double y, double z, double fovY, double viewportHeight, double pixelError) {
    const double eye[3] = {x, y, z};
    return result(cut_.update(rlod::CutCriterion::byView(eye, fovY, viewportHeight, pixelError)));
  }
  val updateByError(double maxError) { return result(cut_.update(rlod::CutCriterion::byError(maxError))); }

 private:
  val result(uint64_t changed) {
    val out = cutToJs(cut_.indices(), cut_.vertexCount(), cut_.maxError());
    out.set("changed", static_cast<double>(changed));
    return out;
  }
  rlod::IncrementalCut cut_;
};

// The top of the allocator's heap: malloc only grows it, so after a build it is the build's high-water
// mark (the wasm memory itself may have grown further, in steps).
double heapTop() { return static_cast<double>(reinterpret_cast<uintptr_t>(sbrk(0))); }

}  // namespace

EMSCRIPTEN_BINDINGS(restricted_lod) {
  emscripten::value_object<rlod::Options>("Options")
      .field("maxDegree", &rlod::Options::maxDegree)
      .field("maxSteps", &rlod::Options::maxSteps)
      .field("keepBoundary", &rlod::Options::keepBoundary)
      .field("mode", &getMode, &setMode)
      .field("priority", &getPriority, &setPriority)
      .field("maxNormalTurn", &rlod::Options::maxNormalTurn)
      .field("roundFraction", &rlod::Options::roundFraction)
      .field("minVertices", &rlod::Options::minVertices)
      .field("stopFraction", &rlod::Options::stopFraction)
      .field("maxError", &rlod::Options::maxError)
      .field("maxLevels", &getMaxLevels, &setMaxLevels);
  emscripten::function("defaultOptions", &defaultOptions);
  emscripten::function("checkOptions", &checkOptions);
  emscripten::function("optionChoices", &optionChoices);
  emscripten::function("heapTop", &heapTop);
  emscripten::class_<TriangulationHandle>("TriangulationHandle")
      .constructor<>()
      .function("build", &TriangulationHandle::build)
      .function("inputVertexCount", &TriangulationHandle::inputVertexCount)
      .function("vertexCount", &TriangulationHandle::vertexCount)
      .function("triangleCount", &TriangulationHandle::triangleCount)
      .function("degree", &TriangulationHandle::degree)
      .function("isBoundary", &TriangulationHandle::isBoundary)
      .function("indices", &TriangulationHandle::indices)
      .function("link", &TriangulationHandle::link)
      .function("oneStepTargets", &TriangulationHandle::oneStepTargets)
      .function("contractibility", &TriangulationHandle::contractibility)
      .function("contract", &TriangulationHandle::contract)
      .function("flip", &TriangulationHandle::flip)
      .function("pin", &TriangulationHandle::pin)
      .function("pinEdges", &TriangulationHandle::pinEdges)
      .function("round", &TriangulationHandle::round)
      .function("validate", &TriangulationHandle::validate);
  emscripten::class_<HierarchyHandle>("HierarchyHandle")
      .constructor<>()
      .function("build", &HierarchyHandle::build)
      .function("finishAsync", &HierarchyHandle::finishAsync)
      .function("levelCount", &HierarchyHandle::levelCount)
      .function("levelForError", &HierarchyHandle::levelForError)
      .function("levelForTriangles", &HierarchyHandle::levelForTriangles)
      .function("levelVertexCount", &HierarchyHandle::levelVertexCount)
      .function("levelTriangleCount", &HierarchyHandle::levelTriangleCount)
      .function("levelIndices", &HierarchyHandle::levelIndices)
      .function("locate", &HierarchyHandle::locate)
      .function("stats", &HierarchyHandle::stats)
      .function("maxErrors", &HierarchyHandle::maxErrors)
      .function("dagEdges", &HierarchyHandle::dagEdges)
      .function("supportsCuts", &HierarchyHandle::supportsCuts)
      .function("isSurface", &HierarchyHandle::isSurface)
      .function("extractByError", &HierarchyHandle::extractByError)
      .function("extractByView", &HierarchyHandle::extractByView);
  emscripten::class_<CutHandle>("CutHandle")
      .constructor<const HierarchyHandle&>()
      .function("updateByView", &CutHandle::updateByView)
      .function("updateByError", &CutHandle::updateByError);
}
