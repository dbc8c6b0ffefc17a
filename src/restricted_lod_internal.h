// What the wasm bindings, the native benchmarks, the fuzz targets and the native tests use beyond
// the public interface (src/restricted_lod.h): the triangulation and its step-by-step edits, one
// vertex's contraction, the predicates, and the parts of a build in workers. Not a stable contract.
#pragma once
#include "restricted_lod.h"

#include "build/regions/coordinator.h"     // Coordinator: the step machine of a build in workers
#include "build/regions/region_session.h"  // RegionSession: one region of a build in workers
#include "build/regions/region_wire.h"     // regions and their parts as bytes, between instances
#include "contraction/contraction.h"       // Contractor: one vertex's smallest-k plan, and carrying it out
#include "geometry/predicates.h"           // orient2d: the exact orientation predicate every decision uses
#include "geometry/simple_polygon.h"       // findSelfIntersection: the exact test that a polygon is simple
#include "mesh/triangulation.h"            // Triangulation: the mesh, its checks and step-by-step edits
#include "rounds/round_mode.h"             // Contraction
#include "rounds/triangulation_rounds.h"   // TriangulationRounds: rounds outside a build
