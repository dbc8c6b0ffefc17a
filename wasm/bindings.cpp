// embind bindings: thin handles over the core. Arrays arrive as pointers into the wasm heap (the JS
// wrapper copies typed arrays there) and leave as fresh JS typed arrays (copies, so they stay valid
// after later calls and memory growth). Errors are returned as strings for the wrapper to throw:
// the module is built without C++ exceptions and must stay usable after bad input.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <string>
#include <vector>

#include "contraction.h"
#include "hierarchy.h"
#include "rounds.h"
#include "triangulation.h"

using emscripten::val;

namespace {

// Reads stride-2 or stride-3 float32/float64 positions into coordinates of the same precision, with
// heights when the stride is 3.
template <typename T>
void readInto(const T* p, uint32_t vertexCount, int stride, std::vector<T>& xy, std::vector<T>& z) {
  xy.resize(2 * static_cast<size_t>(vertexCount));
  if (stride == 3) z.resize(vertexCount);
  for (size_t v = 0; v < vertexCount; ++v) {
    xy[2 * v] = p[v * stride];
    xy[2 * v + 1] = p[v * stride + 1];
    if (stride == 3) z[v] = p[v * stride + 2];
  }
}

rlod::Coordinates readPositions(uintptr_t pointer, uint32_t vertexCount, int stride, bool isDouble) {
  if (isDouble) {
    std::vector<double> xy, z;
    readInto(reinterpret_cast<const double*>(pointer), vertexCount, stride, xy, z);
    return rlod::Coordinates::fromDoubles(std::move(xy), std::move(z));
  }
  std::vector<float> xy, z;
  readInto(reinterpret_cast<const float*>(pointer), vertexCount, stride, xy, z);
  return rlod::Coordinates::fromFloats(std::move(xy), std::move(z));
}

template <typename T>
val copyToJs(const char* type, const std::vector<T>& data) {
  return val::global(type).new_(emscripten::typed_memory_view(data.size(), data.data()));
}

val uint32Array(const std::vector<uint32_t>& data) { return copyToJs("Uint32Array", data); }

class TriangulationHandle {
 public:
  std::string build(uintptr_t positions, uint32_t vertexCount, int stride, bool isDouble, uintptr_t indices,
                    uint32_t triangleCount, bool keepBoundary) {
    rules_.keepBoundary = keepBoundary;
    const rlod::Status status = t_.build(readPositions(positions, vertexCount, stride, isDouble),
                                         reinterpret_cast<const uint32_t*>(indices), triangleCount);
    return status.ok ? std::string() : status.message;
  }

  uint32_t inputVertexCount() const { return t_.inputVertexCount(); }
  uint32_t vertexCount() const { return t_.vertexCount(); }
  uint32_t triangleCount() const { return t_.triangleCount(); }
  int degree(uint32_t v) const { return t_.degree(v); }
  bool isBoundary(uint32_t v) const { return t_.isBoundary(v); }
  bool isAlive(uint32_t v) const { return t_.isAlive(v); }
  bool isLocked(uint32_t v) const { return v < t_.inputVertexCount() && t_.isLocked(v); }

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
    rlod::ContractionRules rules = rules_;
    rules.maxSteps = 1;
    if (contractor_.plan(t_, v, rules) == rlod::Immovable::kMovable) {
      std::vector<int32_t> positions;
      planner_.oneStepTargets(t_.coordinates(), contractor_.star(), positions);
      for (int32_t p : positions) out.push_back(contractor_.star().link[p]);
    }
    return uint32Array(out);
  }

  val contractibility(uint32_t v) {
    if (contractor_.plan(t_, v, unlimited()) != rlod::Immovable::kMovable) return val::null();
    val result = val::object();
    result.set("k", contractor_.plan().k);
    result.set("target", contractor_.star().link[contractor_.plan().target]);
    result.set("flips", static_cast<int>(contractor_.plan().flipped.size()));
    val flipped = val::array();
    for (int32_t p : contractor_.plan().flipped) flipped.call<void>("push", contractor_.star().link[p]);
    result.set("flipped", flipped);
    return result;
  }

  // {k, target, flips} or a string naming why v cannot be contracted.
  val contract(uint32_t v) {
    const rlod::Immovable why = contractor_.plan(t_, v, unlimited());
    if (why != rlod::Immovable::kMovable) return val(reason(v, why));
    val result = val::object();
    result.set("k", contractor_.plan().k);
    result.set("flips", static_cast<int>(contractor_.plan().flipped.size()));
    result.set("target", contractor_.apply(t_, nullptr));
    return result;
  }

  bool flip(uint32_t a, uint32_t b) { return t_.flip(a, b); }

  std::string pin(uintptr_t ids, uint32_t count) {
    const rlod::Status s = t_.pin(reinterpret_cast<const uint32_t*>(ids), count);
    return s.ok ? std::string() : s.message;
  }

  std::string pinEdges(uintptr_t pairs, uint32_t pairCount) {
    const rlod::Status s = t_.pinEdges(reinterpret_cast<const uint32_t*>(pairs), pairCount);
    return s.ok ? std::string() : s.message;
  }

  val round(int maxDegree, int maxSteps) {
    rlod::RoundRunner runner(t_);
    rlod::RoundOptions options;
    options.maxDegree = maxDegree;
    options.maxSteps = maxSteps;
    options.keepBoundary = rules_.keepBoundary;
    std::vector<uint32_t> chosen;
    std::vector<rlod::Contraction> done;
    runner.select(options, chosen);
    runner.contract(done, nullptr);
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
  rlod::ContractionRules unlimited() const {
    rlod::ContractionRules rules = rules_;
    rules.maxSteps = 1 << 20;
    return rules;
  }

  std::string reason(uint32_t v, rlod::Immovable why) const {
    const std::string name = "vertex " + std::to_string(v);
    switch (why) {
      case rlod::Immovable::kRemoved: return name + " is not in the triangulation (removed or unused)";
      case rlod::Immovable::kPinned: return name + " is pinned";
      case rlod::Immovable::kBoundaryCorner: return name + " is a boundary corner";
      case rlod::Immovable::kKeptBoundary: return name + " is on the boundary and keepBoundary is set";
      case rlod::Immovable::kTooHighDegree: return name + " has too high a degree";
      default: return name + " has no contraction plan";
    }
  }

  rlod::Triangulation t_;
  rlod::ContractionRules rules_;
  rlod::Contractor contractor_;
  rlod::ContractionPlanner planner_;
};

class HierarchyHandle {
 public:
  ~HierarchyHandle() { std::free(indices_); }

  // Takes the coordinates (x, y, and z as heights when stride is 3) from the positions the wrapper
  // copied into the heap; the wrapper frees that copy before build(), so it never overlaps the build.
  void setPositions(uintptr_t positions, uint32_t vertexCount, int stride, bool isDouble) {
    coordinates_ = readPositions(positions, vertexCount, stride, isDouble);
  }

  // Takes ownership of a malloc'd copy of the indices: level 0 reads it for the handle's lifetime.
  void adoptIndices(uintptr_t indices) {
    std::free(indices_);
    indices_ = reinterpret_cast<uint32_t*>(indices);
  }

  // Builds everything; returns "" or an error message. Options arrive already checked by the wrapper.
  std::string build(uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount, uintptr_t pinnedEdges,
                    uint32_t pinnedEdgeCount, val options, val onProgress) {
    const auto start = std::chrono::steady_clock::now();
    rlod::Triangulation t;
    rlod::Status status = t.build(std::move(coordinates_), indices_, triangleCount);
    if (status.ok) status = t.pin(reinterpret_cast<const uint32_t*>(pinned), pinnedCount);
    if (status.ok) status = t.pinEdges(reinterpret_cast<const uint32_t*>(pinnedEdges), pinnedEdgeCount);
    if (!status.ok) return status.message;

    rlod::HierarchyOptions o;
    o.round.maxDegree = options["maxDegree"].as<int>();
    o.round.maxSteps = options["maxSteps"].as<int>();
    o.round.keepBoundary = options["keepBoundary"].as<bool>();
    o.round.priority = options["priority"].as<std::string>() == "error" ? rlod::Priority::kError : rlod::Priority::kIndex;
    o.minVertices = options["minVertices"].as<uint32_t>();
    o.stopFraction = options["stopFraction"].as<double>();
    o.maxLevels = options["maxLevels"].as<uint32_t>();
    const bool report = !onProgress.isNull() && !onProgress.isUndefined();
    status = h_.build(t, indices_, o, [&](int round, uint32_t vertices) {
      if (report) onProgress(round, vertices);
    });
    if (!status.ok) return status.message;
    buildMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return std::string();
  }

  int levelCount() const { return h_.levelCount(); }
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
    result.set("buildMs", buildMs_);
    result.set("dagNodes", static_cast<double>(h_.nodeCount()));
    result.set("dagEdges", static_cast<double>(h_.edgeCount()));
    result.set("memoryBytes", static_cast<double>(h_.memoryBytes()));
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

  // Per-level maximum vertical error: a walk through the DAG, so the wrapper asks for it only when
  // it is read.
  val maxErrors() const {
    return copyToJs("Float64Array", h_.levelMaxErrors());
  }

 private:
  rlod::Coordinates coordinates_;  // until build() hands them on
  uint32_t* indices_ = nullptr;  // owned (malloc'd by the wrapper)
  rlod::Hierarchy h_;
  double buildMs_ = 0;
};

// The top of the allocator's heap: malloc only grows it, so after a build it is the build's high-water
// mark (the wasm memory itself may have grown further, in steps).
double heapTop() { return static_cast<double>(reinterpret_cast<uintptr_t>(sbrk(0))); }

}  // namespace

EMSCRIPTEN_BINDINGS(restricted_lod) {
  emscripten::function("heapTop", &heapTop);
  emscripten::class_<TriangulationHandle>("TriangulationHandle")
      .constructor<>()
      .function("build", &TriangulationHandle::build)
      .function("inputVertexCount", &TriangulationHandle::inputVertexCount)
      .function("vertexCount", &TriangulationHandle::vertexCount)
      .function("triangleCount", &TriangulationHandle::triangleCount)
      .function("degree", &TriangulationHandle::degree)
      .function("isBoundary", &TriangulationHandle::isBoundary)
      .function("isAlive", &TriangulationHandle::isAlive)
      .function("isLocked", &TriangulationHandle::isLocked)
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
      .function("setPositions", &HierarchyHandle::setPositions)
      .function("adoptIndices", &HierarchyHandle::adoptIndices)
      .function("build", &HierarchyHandle::build)
      .function("levelCount", &HierarchyHandle::levelCount)
      .function("levelVertexCount", &HierarchyHandle::levelVertexCount)
      .function("levelTriangleCount", &HierarchyHandle::levelTriangleCount)
      .function("levelIndices", &HierarchyHandle::levelIndices)
      .function("locate", &HierarchyHandle::locate)
      .function("stats", &HierarchyHandle::stats)
      .function("maxErrors", &HierarchyHandle::maxErrors);
}
