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
                                    uintptr_t pinnedEdges, uint32_t pinnedEdgeCount, const rlod::Options& options) {
  return messageOf(build_.start(
      inputOf(positions, stride, vertexCount, isDouble, indices, triangleCount, pinned, pinnedCount, pinnedEdges, pinnedEdgeCount),
      options));
}

val AsyncBuildHandle::nextRound() {
  if (!build_.nextRound(plan_)) return val::null();
  val plan = val::object();
  plan.set("options", plan_.options);
  plan.set("want", plan_.want);
  plan.set("fewest", static_cast<double>(plan_.fewest));
  plan.set("dearest", plan_.dearest);
  return plan;
}

val AsyncBuildHandle::partition(int regions, int parity) {
  uint32_t locked = 0;
  std::vector<rlod::RegionMesh> meshes = build_.partition(regions, parity, locked);
  val out = val::object();
  val list = val::array();
  outbox_.clear();
  for (rlod::RegionMesh& m : meshes) {
    list.call<void>("push", outbox_.put(rlod::serializeRegion(m)));
    m = rlod::RegionMesh();  // each region's memory goes back before the next is written out
  }
  out.set("regions", list);
  out.set("locked", locked);
  return out;
}

void AsyncBuildHandle::beginChoice(val histograms) {
  std::vector<std::vector<uint32_t>> lines;
  const int n = histograms["length"].as<int>();
  for (int r = 0; r < n; ++r) lines.push_back(uint32s(histograms[r]));
  build_.beginChoice(plan_, std::move(lines));
}

val AsyncBuildHandle::nextBound(val admitted) {
  double bound;
  std::vector<uint32_t> caps;
  if (!build_.nextBound(uint32s(admitted), bound, caps)) return val::null();
  val out = val::object();
  out.set("bound", bound);
  out.set("caps", copyToJs("Uint32Array", caps));
  return out;
}

double AsyncBuildHandle::appendRecords(uintptr_t words, uint32_t wordCount, uint32_t recordCount) {
  HandedOver block(words);
  return build_.appendRecords(block.as<uint32_t>(), wordCount, recordCount);
}

val AsyncBuildHandle::endRound(uint32_t removed, val steps, uint32_t triangles, double maxError, val onProgress) {
  bool cancelled = false;
  const bool goOn = build_.endRound(removed, uint32s(steps), triangles, maxError, progressOf(onProgress), cancelled);
  val out = val::object();
  out.set("goOn", goOn);
  out.set("cancelled", cancelled);
  return out;
}

std::string AsyncBuildHandle::addParts(uintptr_t bytes, uint32_t size) {
  HandedOver block(bytes);
  rlod::MeshParts parts;
  const rlod::Status status = rlod::deserializeParts(block.as<uint8_t>(), size, parts);
  if (status.ok) build_.addParts(std::move(parts));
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
      .function("vertexCount", &AsyncBuildHandle::vertexCount)
      .function("levelCount", &AsyncBuildHandle::levelCount)
      .function("regionsPay", &AsyncBuildHandle::regionsPay)
      .function("tooFew", &AsyncBuildHandle::tooFew)
      .function("phaseOver", &AsyncBuildHandle::phaseOver)
      .function("nextRound", &AsyncBuildHandle::nextRound)
      .function("partition", &AsyncBuildHandle::partition)
      .function("beginChoice", &AsyncBuildHandle::beginChoice)
      .function("nextBound", &AsyncBuildHandle::nextBound)
      .function("appendRecords", &AsyncBuildHandle::appendRecords)
      .function("endRound", &AsyncBuildHandle::endRound)
      .function("addParts", &AsyncBuildHandle::addParts);
  emscripten::class_<RegionSessionHandle>("RegionSessionHandle")
      .constructor<bool, const rlod::Options&>()
      .function("build", &RegionSessionHandle::build)
      .function("prepare", &RegionSessionHandle::prepare)
      .function("admit", &RegionSessionHandle::admit)
      .function("contract", &RegionSessionHandle::contract)
      .function("assignNumbers", &RegionSessionHandle::assignNumbers)
      .function("exportParts", &RegionSessionHandle::exportParts);
}
