// Cuts through the hierarchy: meshes that mix levels, refined where an error bound or a view needs
// it and coarse elsewhere, over the same vertex buffer.
//
// A cut applies a set of contractions closed under dependency (a contraction depends on those that
// made its star's triangles); its triangles are those made by applied contractions (or the input)
// and consumed by none that is applied, and they tile the domain (docs/DESIGN.md, fact 6). A
// criterion accepts or rejects each contraction; the cut applies exactly the accepted ones. Errors
// and spheres of contractions never decrease along dependencies (Hierarchy::CutBound), so a
// criterion built on them accepts a contraction only with everything it depends on: the accepted
// set is closed, and unique, whether found from scratch or by updating a previous cut.
//
// Needs a hierarchy built with carried errors (priority kError, heights).
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "hierarchy/hierarchy.h"

namespace rlod {

struct CutCriterion {
  enum class Kind { kError, kView } kind = Kind::kError;
  // kError: every triangle's vertical error at most this.
  double maxError = 0;
  // kView: every triangle's vertical error, seen from `eye` at its distance, at most `pixelError`
  // pixels on a viewport `viewportHeight` pixels tall under vertical field of view `fovY` (radians).
  double eye[3] = {0, 0, 0};
  double fovY = 1, viewportHeight = 1, pixelError = 1;

  static CutCriterion byError(double maxError);
  static CutCriterion byView(const double eye[3], double fovY, double viewportHeight, double pixelError);
  // Whether contraction c may be applied (c == 0, the input, always), given its bound.
  bool accepts(const Hierarchy& h, uint32_t c) const {
    if (c == 0) return true;
    return kind == Kind::kError ? acceptsError(h.cutError(c)) : accepts(h.cutGrid(), h.cutBound(c));
  }
  bool accepts(const Hierarchy::CutGrid& grid, const Hierarchy::CutBound& b) const;

 private:
  // A triangle exactly at the bound is left out: whoever measures it again, in another order of
  // floating-point operations, may find it a hair over (heights in tenths of a metre make errors of
  // exactly 1 m common). The margin is far above any such rounding and far below any error of note.
  static constexpr double kMargin = 1 - 1e-9;
  bool acceptsError(float error) const { return error <= maxError * kMargin; }
  double pixelsPerUnit() const { return viewportHeight / (2 * std::tan(fovY / 2)); }
};

struct Cut {
  std::vector<uint32_t> indices;  // three vertex ids per triangle, counter-clockwise
  double maxError = 0;            // the largest error of its triangles (true, as floats rounded up)
  uint32_t vertexCount = 0;
};

// The cut for a criterion, found from the coarsest level down: time proportional to the cut plus
// the contractions it leaves out.
void extractCut(const Hierarchy& h, const CutCriterion& criterion, Cut& out);

// A cut kept between views: update() refines where the new criterion rejects applied contractions
// and coarsens where it accepts left-out ones, from the previous cut, in time proportional to the
// cut plus the changes. Holds about 90 bytes per input vertex; the hierarchy must outlive it.
class IncrementalCut {
 public:
  explicit IncrementalCut(const Hierarchy& h);
  // Moves the cut to the criterion's (the first call finds it from scratch); returns how many
  // triangles left or entered it.
  uint64_t update(const CutCriterion& criterion);
  // The current cut's triangles (in no particular order) and their largest error.
  const std::vector<uint32_t>& indices() const { return corners_; }
  double maxError() const;
  uint32_t triangleCount() const { return static_cast<uint32_t>(ids_.size()); }
  uint32_t vertexCount() const { return vertices_; }

 private:
  static constexpr uint32_t kNone = 0xFFFFFFFFu;
  // Triangle ids: sector j of record c is sectorBase_[c] + j; the coarsest level's triangle k is
  // sectorBase_.back() + k.
  uint32_t finalId(uint32_t k) const { return sectorBase_.back() + k; }
  bool exposed(uint32_t id) const { return position_[id] != kNone; }
  void expose(uint32_t id, const uint32_t corners[3], float error);
  void hide(uint32_t id);
  // Whether every triangle contraction c made, or every triangle of c's star, is in the cut.
  bool madeAllExposed(uint32_t c) const;
  bool starAllExposed(uint32_t c) const;
  void undo(uint32_t c);
  void apply(uint32_t c);
  void exposeMadeBy(uint32_t c);
  void start(const CutCriterion& criterion);

  // The two fronts of the cut, each with the bounds of its members at hand so that scanning them
  // reads memory in order: applied contractions all of whose triangles are in the cut (those that
  // can be undone), and left-out ones all of whose star is in the cut (those that can be applied).
  struct Front {
    struct Entry {
      uint32_t contraction;
      Hierarchy::CutBound bound;
    };
    std::vector<Entry> entries;
    std::vector<uint32_t> position;  // per contraction, kNone when outside
    std::vector<uint32_t> added;     // contractions added since last cleared
    bool has(uint32_t c) const { return position[c] != kNone; }
    void add(uint32_t c, const Hierarchy::CutBound& b);
    void remove(uint32_t c);
  };
  // Puts c in or out of a front as its state now says.
  void refreshFronts(uint32_t c);

  const Hierarchy& h_;
  std::vector<uint32_t> sectorBase_;            // per record (index c), and the total at the end
  std::vector<uint32_t> makerOf_, consumerOf_;  // per triangle id (consumer kNone: coarsest level)
  std::vector<uint32_t> madeStart_, made_;      // per contraction: the triangle ids it made (CSR)
  std::vector<uint8_t> applied_;                // per contraction (index c); 0 is the input, applied
  std::vector<uint32_t> position_;              // per triangle id: its place in the cut, or kNone
  std::vector<uint32_t> ids_, corners_;         // the cut: ids, and three corners each
  std::vector<float> errors_;
  std::vector<uint16_t> uses_;  // per vertex: triangles of the cut at it
  uint32_t vertices_ = 0;
  Front undoable_, applicable_;
  std::vector<uint32_t> work_;
  uint64_t changed_ = 0;
  bool started_ = false;
  ContractionRecord record_;
};

}  // namespace rlod
