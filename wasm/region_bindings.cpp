#include "region_bindings.h"

#include <emscripten/bind.h>

#include <cmath>
#include <vector>

#include "binding_support.h"

using emscripten::val;
using namespace bindings;

namespace {

std::vector<uint32_t> uint32s(const val& array) { return emscripten::convertJSArrayToNumberVector<uint32_t>(array); }

template <typename T>
val placed(const std::vector<T>& data) {
  val out = val::object();
  out.set("pointer", static_cast<double>(reinterpret_cast<uintptr_t>(data.data())));
  out.set("length", static_cast<double>(data.size()));
  return out;
}

}  // namespace

val Outbox::put(std::vector<uint8_t> bytes) {
  held_.push_back(std::move(bytes));
  return placed(held_.back());
}

val Outbox::put(std::vector<uint32_t> words) {
  words_.push_back(std::move(words));
  return placed(words_.back());
}

std::string AsyncBuildHandle::start(uintptr_t positions, int stride, uint32_t vertexCount, bool isDouble,
                                    uintptr_t indices, uint32_t triangleCount, uintptr_t pinned, uint32_t pinnedCount,
                                    uintptr_t pinnedEdges, uint32_t pinnedEdgeCount, const rlod::Options& options,
                                    int workers) {
  return messageOf(coordinator_.start(inputOf(positions, stride, vertexCount, isDouble, indices, triangleCount, pinned,
                                              pinnedCount, pinnedEdges, pinnedEdgeCount),
                                      options, workers));
}

val AsyncBuildHandle::next() {
  using Kind = rlod::RegionStep::Kind;
  rlod::RegionStep step = coordinator_.next();
  static const char* const kNames[] = {"build", "prepare", "admit", "contract", "export", "finish"};
  val out = val::object();
  out.set("kind", std::string(kNames[static_cast<int>(step.kind)]));
  if (step.kind == Kind::kBuild) {
    val list = val::array();
    outbox_.clear();
    for (std::vector<uint8_t>& bytes : step.meshes) list.call<void>("push", outbox_.put(std::move(bytes)));
    out.set("regions", list);
  }
  if (step.kind == Kind::kPrepare) {
    out.set("options", step.plan.options);
    out.set("fewest", static_cast<double>(step.plan.fewest));
    out.set("levelVertices", step.levelVertices);
  }
  if (step.kind == Kind::kAdmit) {
    out.set("bound", step.bound);
    out.set("caps", copyToJs("Uint32Array", step.caps));
  }
  if (step.kind == Kind::kPrepare || step.kind == Kind::kExport)
    out.set("first", copyToJs("Uint32Array", step.firstNumbers));
  return out;
}

void AsyncBuildHandle::tookHistograms(val histograms) {
  std::vector<std::vector<uint32_t>> lines;
  const int n = histograms["length"].as<int>();
  for (int r = 0; r < n; ++r) lines.push_back(uint32s(histograms[r]));
  coordinator_.tookHistograms(std::move(lines));
}

void AsyncBuildHandle::tookAdmitted(val admitted) { coordinator_.tookAdmitted(uint32s(admitted)); }

std::string AsyncBuildHandle::tookRound(uintptr_t words, uint32_t wordCount, uint32_t recordCount, uint32_t removed,
                                        val steps, uint32_t triangles, double maxError) {
  HandedOver block(words);
  return messageOf(coordinator_.tookRound(block.as<uint32_t>(), wordCount, recordCount, removed, uint32s(steps),
                                          triangles, maxError));
}

std::string AsyncBuildHandle::endRound(val onProgress) {
  const rlod::Status status = coordinator_.endRound(progressOf(onProgress));
  return status.cancelled ? "cancelled" : messageOf(status);
}

std::string AsyncBuildHandle::tookParts(uintptr_t bytes, uint32_t size) {
  HandedOver block(bytes);
  rlod::MeshParts parts;
  const rlod::Status status = rlod::deserializeParts(block.as<uint8_t>(), size, parts);
  if (status.ok) coordinator_.tookParts(std::move(parts));
  return messageOf(status);
}

std::string RegionSessionHandle::build(uintptr_t bytes, uint32_t size) {
  HandedOver block(bytes);
  rlod::RegionMesh mesh;
  rlod::Status status = rlod::deserializeRegion(block.as<uint8_t>(), size, mesh);
  block.free();
  if (status.ok) status = session_->build(std::move(mesh));
  return messageOf(status);
}

val RegionSessionHandle::prepare(const rlod::Options& options, double fewest, uint32_t levelVertexCount) {
  std::vector<uint32_t> histogram;
  session_->prepare(options, static_cast<size_t>(fewest), levelVertexCount, histogram);
  return copyToJs("Uint32Array", histogram);
}

val RegionSessionHandle::contract() {
  rlod::RegionRound round;
  session_->contract(round);
  val out = val::object();
  outbox_.clear();
  out.set("records", outbox_.put(std::move(round.records)));
  out.set("recordCount", round.recordCount);
  out.set("removed", round.removed);
  out.set("steps", copyToJs("Uint32Array", round.steps));
  out.set("triangles", round.triangles);
  out.set("maxError", round.maxError);
  return out;
}

val RegionSessionHandle::exportParts() {
  outbox_.clear();
  return outbox_.put(rlod::serializeParts(session_->exportParts()));
}

EMSCRIPTEN_BINDINGS(region_builds) {
  emscripten::class_<AsyncBuildHandle>("AsyncBuildHandle")
      .constructor<>()
      .function("start", &AsyncBuildHandle::start)
      .function("isSurface", &AsyncBuildHandle::isSurface)
      .function("next", &AsyncBuildHandle::next)
      .function("tookBuilt", &AsyncBuildHandle::tookBuilt)
      .function("tookHistograms", &AsyncBuildHandle::tookHistograms)
      .function("tookAdmitted", &AsyncBuildHandle::tookAdmitted)
      .function("tookRound", &AsyncBuildHandle::tookRound)
      .function("endRound", &AsyncBuildHandle::endRound)
      .function("tookParts", &AsyncBuildHandle::tookParts);
  emscripten::class_<RegionSessionHandle>("RegionSessionHandle")
      .constructor<bool, const rlod::Options&>()
      .function("build", &RegionSessionHandle::build)
      .function("prepare", &RegionSessionHandle::prepare)
      .function("admit", &RegionSessionHandle::admit)
      .function("contract", &RegionSessionHandle::contract)
      .function("assignNumbers", &RegionSessionHandle::assignNumbers)
      .function("exportParts", &RegionSessionHandle::exportParts);
}
