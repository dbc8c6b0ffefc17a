// Error quadrics (Garland and Heckbert): the area-weighted sum of squared distances to the planes of
// the input triangles a vertex has gathered, the cost surface mode ranks contractions by.
//
// Each quadric is stored relative to its own vertex's position: Q(p + d) = d'Ad + 2b'd + c. Near
// the vertex, where every candidate target lies, the terms are as small as the distances they
// measure, so floats keep them accurately (absolute coordinates would cancel digits away). Merging
// v's quadric into its target t re-centres it on t, in double.
#pragma once
#include "space_geometry.h"

namespace rlod {

struct Quadric {
  float a00 = 0, a01 = 0, a02 = 0, a11 = 0, a12 = 0, a22 = 0;  // A, symmetric
  float b0 = 0, b1 = 0, b2 = 0, c = 0;
  float weight = 0;  // the area gathered

  // Adds the plane through the vertex with normal `normal` (any length), with weight w.
  void addPlaneThroughVertex(Vec3 normal, double w) {
    const double len = length(normal);
    if (!(len > 0) || !(w > 0)) return;
    const Vec3 n = (1 / len) * normal;
    a00 += static_cast<float>(w * n.x * n.x), a01 += static_cast<float>(w * n.x * n.y);
    a02 += static_cast<float>(w * n.x * n.z), a11 += static_cast<float>(w * n.y * n.y);
    a12 += static_cast<float>(w * n.y * n.z), a22 += static_cast<float>(w * n.z * n.z);
    weight += static_cast<float>(w);
  }

  // The terms addPlaneThroughVertex() adds, to add the same plane at several vertices with
  // addPlane(): the same sums, with the plane's terms computed once.
  static Quadric planeThroughVertex(Vec3 normal, double w) {
    Quadric plane;
    plane.addPlaneThroughVertex(normal, w);
    return plane;
  }
  void addPlane(const Quadric& plane) {
    a00 += plane.a00, a01 += plane.a01, a02 += plane.a02, a11 += plane.a11, a12 += plane.a12, a22 += plane.a22;
    weight += plane.weight;
  }

  // Q at the vertex's position plus d, unnormalised (area times squared distance).
  double at(Vec3 d) const { return wide().at(d); }
  // The mean squared distance to the gathered planes at the vertex's position plus d.
  double meanSquaredAt(Vec3 d) const { return weight > 0 ? at(d) / weight : 0; }

  // The quadric widened to double once, for pricing many targets of one vertex (widening a float is
  // exact, so Quadric::at() is Wide's at(), bit for bit).
  struct Wide {
    double a00, a01, a02, a11, a12, a22, b0, b1, b2, c, weight;
    // Q at the vertex's position plus d, unnormalised (area times squared distance).
    double at(Vec3 d) const {
      const double Ad0 = a00 * d.x + a01 * d.y + a02 * d.z;
      const double Ad1 = a01 * d.x + a11 * d.y + a12 * d.z;
      const double Ad2 = a02 * d.x + a12 * d.y + a22 * d.z;
      const double value = d.x * Ad0 + d.y * Ad1 + d.z * Ad2 + 2 * (b0 * d.x + b1 * d.y + b2 * d.z) + c;
      return value > 0 ? value : 0;
    }
    // meanSquaredAt() of a value of at(): dividing by the weight is monotonic, so the smallest
    // mean over several targets is the smallest at() divided once.
    double mean(double value) const { return weight > 0 ? value / weight : 0; }
  };
  Wide wide() const { return {a00, a01, a02, a11, a12, a22, b0, b1, b2, c, weight}; }

  // Adds `other`, centred at a point `offset` away from this quadric's vertex (other's vertex minus
  // this one's).
  void addCentredAt(const Quadric& other, Vec3 offset) {
    // other(x) with x = p + d and other's centre q = p + offset: e = d - offset.
    const Vec3 e = -1.0 * offset;
    const double Ae0 = other.a00 * e.x + other.a01 * e.y + other.a02 * e.z;
    const double Ae1 = other.a01 * e.x + other.a11 * e.y + other.a12 * e.z;
    const double Ae2 = other.a02 * e.x + other.a12 * e.y + other.a22 * e.z;
    a00 += other.a00, a01 += other.a01, a02 += other.a02, a11 += other.a11, a12 += other.a12, a22 += other.a22;
    b0 += static_cast<float>(other.b0 + Ae0);
    b1 += static_cast<float>(other.b1 + Ae1);
    b2 += static_cast<float>(other.b2 + Ae2);
    c += static_cast<float>(other.at(e));
    weight += other.weight;
  }
};

}  // namespace rlod
