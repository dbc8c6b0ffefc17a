// A minimal OBJ reader for the tests: vertex positions ("v x y z") and faces ("f a b c ...", with or
// without /vt/vn parts, negative indices counted from the end), polygons split into fans.
#pragma once
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rlod::testing {

struct ObjMesh {
  std::vector<double> positions;  // x, y, z per vertex
  std::vector<uint32_t> indices;  // three per triangle
  uint32_t vertexCount() const { return static_cast<uint32_t>(positions.size() / 3); }
};

// Empty when the file cannot be read.
inline ObjMesh readObj(const std::string& path) {
  ObjMesh m;
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream s(line);
    std::string kind;
    s >> kind;
    if (kind == "v") {
      double x, y, z;
      s >> x >> y >> z;
      m.positions.insert(m.positions.end(), {x, y, z});
    } else if (kind == "f") {
      std::vector<uint32_t> face;
      std::string corner;
      while (s >> corner) {
        const long i = std::stol(corner.substr(0, corner.find('/')));
        face.push_back(static_cast<uint32_t>(i < 0 ? static_cast<long>(m.vertexCount()) + i : i - 1));
      }
      for (size_t k = 1; k + 1 < face.size(); ++k) m.indices.insert(m.indices.end(), {face[0], face[k], face[k + 1]});
    }
  }
  return m;
}

}  // namespace rlod::testing
