// Every option of a build, with its default, stated once. The wasm bindings expose this struct to
// JavaScript field by field under the same names (wasm/bindings.cpp), and the JS wrapper reads the
// defaults from there, so this header is the only place a default is written.
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "base/status.h"

namespace rlod {

// What the input is taken for (docs/DESIGN.md, "Surface mode").
enum class Mode : uint8_t {
  kAuto,     // planar when x, y is a valid planar triangulation of a disk, else surface (needs z)
  kPlanar,   // x, y a triangulated disk, z (optional) a height
  kSurface,  // x, y, z a 2-manifold triangle mesh in space, closed or open, any number of components
};

// The order in which a round considers candidates.
enum class Priority : uint8_t {
  kError,  // cheapest carried error first: vertical error (planar), distance in space (surface)
  kIndex,  // by vertex id: geometry only, deterministic, fastest
};

struct Options {
  // Candidates have at most this degree (in surface mode under kError, free contractions, which
  // move nothing, also up to degree 128).
  int maxDegree = 6;
  // k of the k-step contractions allowed.
  int maxSteps = 2;
  // true: no boundary vertex moves (terrain tiles that must stitch with their neighbours).
  // false: a boundary vertex lying exactly on the straight segment between its two boundary
  // neighbours may contract along the boundary onto one of them; the domain stays the same.
  bool keepBoundary = false;
  Mode mode = Mode::kAuto;
  Priority priority = Priority::kError;
  // Surface mode: no triangle a contraction makes turns its normal by more than this (radians)
  // against the triangle it replaces over the same link edge (against the star's mean normal for a
  // triangle with no link edge). Measured on scanned and CAD meshes (docs/DESIGN.md): smaller
  // bounds refuse contractions that the carried distance would price cheaply anyway, larger ones let
  // thin folds through.
  double maxNormalTurn = 1.5;
  // Under Priority::kError, a round admits the cheapest contractions until this fraction of its
  // level's vertices is removed, and stops before the expensive ones. Smaller fractions give more,
  // better levels and a deeper hierarchy; near a quarter the independent sets run out and the
  // rounds must take expensive contractions (docs/DESIGN.md, "Error-driven levels").
  double roundFraction = 0.2;
  // Stop when a level has no more than this many vertices.
  uint32_t minVertices = 0;
  // Stop when a round would remove fewer than this fraction of its level's vertices (the paper's
  // constant, which keeps the depth O(log n/m)); 0 runs until no candidate is left.
  double stopFraction = 1.0 / 28.0;
  // Under Priority::kError: no contraction whose price is above this is taken, so every level stays
  // within it (planar: the exact vertical error against the input); the rounds end when no
  // contraction within it is left, or earlier as stopFraction says (0 goes all the way). Infinity:
  // no bound. A terrain tile wants its mesh at an error bound (tiles/tile-mesh.js): rounds past the
  // bound would only be cut away again.
  double maxError = std::numeric_limits<double>::infinity();
  // Levels, the input included; kUnlimited for no limit. The depth never exceeds
  // 8 log2(n / (m + b)) + 8 levels either (m fixed vertices, b boundary vertices).
  uint32_t maxLevels = kUnlimited;

  static constexpr uint32_t kUnlimited = 0xFFFFFFFFu;
};

// The ranges the options must lie in; the message names the option, as the caller spelled it.
Status checkOptions(const Options& options);

// Names of the enum values, as the JavaScript API spells them.
const char* priorityName(Priority priority);
std::vector<std::string> priorityNames();
// False (and `out` unchanged) for an unknown name.
bool parsePriority(const std::string& name, Priority& out);
const char* modeName(Mode mode);
std::vector<std::string> modeNames();
bool parseMode(const std::string& name, Mode& out);

}  // namespace rlod
