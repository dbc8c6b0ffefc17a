// What the round engine (rounds.h) and its two modes (planar_mode.h, surface_mode.h) hand each
// other.
#pragma once
#include <cstdint>
#include <vector>

#include "mesh/star.h"

namespace rlod {

// A contraction as carried out: the removed vertex, the one it merged onto, and how.
struct Contraction {
  uint32_t vertex;
  uint32_t target;
  int k;
  int flips;
};

// One contraction as the rounds report it to whoever records the build (hierarchy_recorder.h).
struct ContractionReport {
  const Star& star;                       // as it was before the contraction
  const std::vector<int32_t>& triangles;  // the new triangles, link positions, three each
  const std::vector<int32_t>& newSlots;   // the slot each new triangle was stored in
  // Per sector of the star, the error its triangle carried, when the rounds carry the planar
  // vertical error (cuts need it); null otherwise.
  const float* starErrors;
  double error;  // the largest error of the new triangles (0 without carried errors)
};

class ContractionRecorder {
 public:
  virtual ~ContractionRecorder() = default;
  virtual void recordContraction(const ContractionReport& report) = 0;
};

// A round's chosen vertex, kept between selection and contraction. Independent stars do not change
// each other, so its plan still holds when it is carried out (in surface mode but for the link
// condition, which reads beyond the star).
struct ChosenVertex {
  static constexpr uint8_t kReplan = 0xFF;  // not a kept 1-step target: plan again when carried out
  uint32_t vertex;
  uint8_t target;  // link position of a 1-step plan, or kReplan
  bool fresh;      // planned in this round's selection
};

// What carrying out a chosen vertex's plan gave.
struct CarriedOut {
  bool done;   // false: the plan no longer holds, the vertex waits for a later round
  int target;  // link position of the vertex it merged onto
  int k, flips;
};

}  // namespace rlod
