// libFuzzer target: a random sequence of Triangulation operations on a generated triangulation
// (fuzz_meshes.h), with Triangulation::validate() after every step:
//   contract  Contractor::plan with ContractionRules::unlimited, then apply (the step-by-step API)
//   flip      Triangulation::flip of an edge at a vertex (or of any pair)
//   round     TriangulationRounds select + contract with priority index or error and options from the bytes;
//             consecutive rounds share one runner, as a build's do
//   compact   Triangulation::compact (or TriangulationRounds::compact inside a run of rounds)
//   pin       Triangulation::pin / pinEdges
// Each operation's own promises are checked too: a contraction removes exactly the vertex and
// deg - 2 triangles (deg - 1 on the boundary), a flip keeps the counts, a round's chosen set is
// independent and every chosen vertex is gone afterwards, pinned vertices never go.
//
// Input layout: the mesh bytes (fuzz_meshes.h generateMesh), a byte for float coordinates and
// keepBoundary, then operations of one opcode byte and a few argument bytes each.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <set>
#include <vector>

#include "fuzz_common.h"
#include "fuzz_meshes.h"
#include "restricted_lod_internal.h"

using namespace rlod;
using rlod::fuzz::Bytes;

namespace {

void checkValid(const Triangulation& t, const char* after, int step) {
  const Status s = t.validate();
  FUZZ_CHECK(s.ok, std::string("after ") + after + " (step " + std::to_string(step) + "): " + s.message);
}

uint32_t pickVertex(const Triangulation& t, Bytes& in) {
  const uint32_t n = t.inputVertexCount();
  return n ? static_cast<uint32_t>(in.read<uint16_t>() % n) : 0;
}

uint32_t pickNeighbour(const Triangulation& t, uint32_t v, Bytes& in) {
  std::vector<uint32_t> around;
  t.forEachNeighbour(v, [&](uint32_t u) { around.push_back(u); });
  return around[in.choice(static_cast<uint32_t>(around.size()))];
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in(data, size);
  fuzz::Mesh m = fuzz::generateMesh(in);
  const uint8_t mode = in.byte();
  const bool keepBoundary = mode & 1;
  Coordinates coordinates;
  if (mode & 2) {
    std::vector<float> xy(m.xy.begin(), m.xy.end()), z(m.z.begin(), m.z.end());
    coordinates = Coordinates::fromFloats(xy, z);
  } else {
    coordinates = Coordinates::fromDoubles(m.xy, m.z);
  }
  Triangulation t;
  if (!t.build(std::move(coordinates), m.indices.data(), m.triangleCount()).ok) return 0;
  checkValid(t, "build", 0);

  std::vector<uint8_t> pinned(t.inputVertexCount(), 0);
  std::set<std::pair<uint32_t, uint32_t>> pinnedEdges;
  // A flip must refuse a pinned edge (finding 2, tests/native/fuzz_regressions_test.cpp).
  auto checkPinnedEdges = [&](const char* what) {
    for (const auto& e : pinnedEdges)
      FUZZ_CHECK(t.findHalfEdge(e.first, e.second) >= 0 || t.findHalfEdge(e.second, e.first) >= 0,
                 std::string(what) + ": a pinned edge is gone");
  };
  Contractor contractor;
  std::unique_ptr<TriangulationRounds> runner;  // alive only during a run of consecutive rounds
  for (int step = 1; step <= 200 && !in.empty(); ++step) {
    const uint8_t op = in.byte() % 8;
    if (op != 2 && op != 3) runner.reset();
    const uint32_t vertices = t.vertexCount(), triangles = t.triangleCount();
    switch (op) {
      case 0:
      case 1: {  // contract
        const uint32_t v = pickVertex(t, in);
        const bool alive = t.isAlive(v), boundary = t.isBoundary(v);
        const Immovable why = contractor.plan(t, v, ContractionRules::unlimited(keepBoundary));
        if (!alive) FUZZ_CHECK(why == Immovable::kRemoved, "a removed vertex has a plan or another reason");
        if (why != Immovable::kMovable) break;
        FUZZ_CHECK(!pinned[v], "a pinned vertex is movable");
        const ContractionPlan& plan = contractor.plan();
        FUZZ_CHECK(plan.k >= 1 && plan.target >= 0 && plan.target < contractor.star().size(), "bad plan");
        const uint32_t target = contractor.apply(t, nullptr);
        FUZZ_CHECK(!t.isAlive(v) && t.isAlive(target), "contract: the vertex is still there or its target is gone");
        FUZZ_CHECK(t.vertexCount() == vertices - 1, "contract: vertex count");
        FUZZ_CHECK(t.triangleCount() == triangles - (boundary ? 1 : 2), "contract: triangle count");
        checkValid(t, "contract", step);
        break;
      }
      case 2:
      case 3: {  // round
        Options o;
        o.priority = in.flag() ? Priority::kIndex : Priority::kError;
        o.keepBoundary = keepBoundary;
        static const int kDegrees[] = {6, 3, 4, 5, 8, 12, 64};
        static const int kSteps[] = {2, 1, 3, 6, 100};
        static const double kFractions[] = {0.2, 1, 0.01, 0.5};
        o.maxDegree = kDegrees[in.choice(7)];
        o.maxSteps = kSteps[in.choice(5)];
        o.roundFraction = kFractions[in.choice(4)];
        o.minVertices = in.flag() ? in.byte() : 0;
        if (!runner) runner = std::make_unique<TriangulationRounds>(t);
        std::vector<uint32_t> chosen;
        runner->select(o, &chosen);
        std::set<uint32_t> set(chosen.begin(), chosen.end());
        FUZZ_CHECK(set.size() == chosen.size(), "round: a vertex chosen twice");
        for (uint32_t v : chosen) {
          FUZZ_CHECK(t.isAlive(v) && !pinned[v], "round: chose a removed or pinned vertex");
          FUZZ_CHECK(t.degree(v) <= o.maxDegree, "round: chose a vertex above maxDegree");
          if (keepBoundary) FUZZ_CHECK(!t.isBoundary(v), "round: chose a boundary vertex under keepBoundary");
          t.forEachNeighbour(v,
                             [&](uint32_t u) { FUZZ_CHECK(!set.count(u), "round: two chosen vertices are adjacent"); });
        }
        std::vector<Contraction> done;
        runner->contract(done);
        FUZZ_CHECK(done.size() == chosen.size(), "round: not every chosen vertex was contracted");
        for (const Contraction& c : done) {
          FUZZ_CHECK(!t.isAlive(c.vertex) && t.isAlive(c.target), "round: a contracted vertex is still there");
          FUZZ_CHECK(c.k >= 1 && c.k <= o.maxSteps, "round: k outside 1..maxSteps");
        }
        FUZZ_CHECK(t.vertexCount() == vertices - done.size(), "round: vertex count");
        checkValid(t, "round", step);
        if (in.flag()) {
          runner->compact();
          checkValid(t, "runner compact", step);
        }
        break;
      }
      case 4: {  // flip an edge at a vertex
        const uint32_t a = pickVertex(t, in);
        if (!t.isAlive(a)) break;
        const uint32_t b = pickNeighbour(t, a, in);
        if (t.flip(a, b)) {
          FUZZ_CHECK(t.findHalfEdge(a, b) < 0 && t.findHalfEdge(b, a) < 0, "flip: the edge is still there");
        }
        FUZZ_CHECK(t.vertexCount() == vertices && t.triangleCount() == triangles, "flip: counts changed");
        checkValid(t, "flip", step);
        checkPinnedEdges("flip");
        break;
      }
      case 5: {  // flip any pair (mostly not edges: must be refused)
        const uint32_t a = pickVertex(t, in), b = pickVertex(t, in);
        t.flip(a, b);
        FUZZ_CHECK(t.vertexCount() == vertices && t.triangleCount() == triangles, "flip of a pair: counts changed");
        checkValid(t, "flip of a pair", step);
        checkPinnedEdges("flip of a pair");
        break;
      }
      case 6: {  // pin a vertex, or an edge at it
        const uint32_t v = pickVertex(t, in);
        if (in.flag()) {
          const Status s = t.pin(&v, 1);
          FUZZ_CHECK(s.ok == t.isAlive(v), "pin: ok exactly for a live vertex");
          if (s.ok) pinned[v] = 1;
        } else if (t.isAlive(v)) {
          const uint32_t pair[2] = {v, pickNeighbour(t, v, in)};
          FUZZ_CHECK(t.pinEdges(pair, 1).ok, "pinEdges: an edge was refused");
          pinned[pair[0]] = pinned[pair[1]] = 1;
          pinnedEdges.insert({std::min(pair[0], pair[1]), std::max(pair[0], pair[1])});
        }
        checkValid(t, "pin", step);
        break;
      }
      default: {  // compact
        t.compact();
        FUZZ_CHECK(t.freeSlotCount() == 0 && t.slotCount() == triangles, "compact: slots");
        checkValid(t, "compact", step);
        break;
      }
    }
  }
  for (uint32_t v = 0; v < pinned.size(); ++v) FUZZ_CHECK(!pinned[v] || t.isAlive(v), "a pinned vertex went");
  return 0;
}
