// RegionMesh and MeshParts (region.h) as one block of bytes each, to travel between the wasm
// instances of a build in workers (postMessage carries a buffer whole, and a transferred buffer is
// not copied): a header of counts, then each array in turn, every one starting on an 8-byte boundary.
#pragma once
#include <cstdint>
#include <vector>

#include "base/status.h"
#include "build/regions/region.h"

namespace rlod {

std::vector<uint8_t> serializeRegion(const RegionMesh& mesh);
Status deserializeRegion(const uint8_t* bytes, size_t size, RegionMesh& out);

std::vector<uint8_t> serializeParts(const MeshParts& parts);
Status deserializeParts(const uint8_t* bytes, size_t size, MeshParts& out);

}  // namespace rlod
