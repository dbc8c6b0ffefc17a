#include "build/regions/region_wire.h"

#include <cstring>

namespace rlod {

namespace {

constexpr uint32_t kRegionMagic = 0x524C4431;  // "RLD1"
constexpr uint32_t kPartsMagic = 0x524C5031;   // "RLP1"

// Writes twice: first only counting (measure), then into a buffer of exactly that size, so that a
// region of hundreds of megabytes is never copied while it grows.
class Writer {
 public:
  explicit Writer(uint8_t* out = nullptr) : out_(out) {}
  void scalar(uint64_t v) { put(&v, sizeof v); }
  template <typename T>
  void array(const T* data, size_t count) {
    scalar(count);
    put(data, count * sizeof(T));
    at_ = (at_ + 7) & ~size_t{7};
  }
  template <typename T>
  void array(const std::vector<T>& v) {
    array(v.data(), v.size());
  }
  size_t size() const { return at_; }

 private:
  void put(const void* p, size_t n) {
    if (out_ && n) std::memcpy(out_ + at_, p, n);
    at_ += n;
  }
  uint8_t* out_;
  size_t at_ = 0;
};

// Runs write(Writer&) to measure, then to fill.
template <typename Write>
std::vector<uint8_t> written(Write write) {
  Writer measure;
  write(measure);
  std::vector<uint8_t> bytes(measure.size(), 0);
  Writer fill(bytes.data());
  write(fill);
  return bytes;
}

class Reader {
 public:
  Reader(const uint8_t* bytes, size_t size) : p_(bytes), size_(size) {}
  bool ok() const { return ok_; }
  uint64_t scalar() {
    uint64_t v = 0;
    get(&v, sizeof v);
    return v;
  }
  template <typename T>
  void array(std::vector<T>& out) {
    const uint64_t count = scalar();
    if (!ok_ || count > (size_ - at_) / sizeof(T)) {
      ok_ = false;
      return;
    }
    out.resize(count);
    get(out.data(), count * sizeof(T));
    at_ = (at_ + 7) & ~size_t{7};
  }
  template <typename T>
  ReallocArray<T> reallocArray() {
    std::vector<T> v;
    array(v);
    return ReallocArray<T>::copyOf(v.data(), v.size());
  }

 private:
  void get(void* p, size_t n) {
    if (!ok_ || n > size_ - at_) {
      ok_ = false;
      return;
    }
    if (n) std::memcpy(p, p_ + at_, n);
    at_ += n;
  }
  const uint8_t* p_;
  size_t size_, at_ = 0;
  bool ok_ = true;
};

}  // namespace

std::vector<uint8_t> serializeRegion(const RegionMesh& m) {
  return written([&](Writer& w) {
    w.scalar(kRegionMagic);
    w.array(m.globalOf);
    const Coordinates& c = m.coordinates;
    w.scalar(c.isFloat() ? 1 : 0);
    w.scalar(c.hasHeights() ? 1 : 0);
    if (c.isFloat()) {
      w.array(c.floatXY(), 2 * size_t{c.size()});
      w.array(c.floatZ(), c.hasHeights() ? c.size() : 0);
    } else {
      w.array(c.doubleXY(), 2 * size_t{c.size()});
      w.array(c.doubleZ(), c.hasHeights() ? c.size() : 0);
    }
    w.array(m.locked);
    w.scalar(m.callerCount);
    w.array(m.callerOf);
    w.array(m.corners);
    w.array(m.makers);
    w.array(m.noTwin);
    w.scalar(m.ownedTriangles);
    w.array(m.pointVertex);
    w.array(m.pointTriangle);
    w.array(m.pointError);
    w.array(m.price);
    w.array(m.reach);
  });
}

Status deserializeRegion(const uint8_t* bytes, size_t size, RegionMesh& m) {
  Reader r(bytes, size);
  if (r.scalar() != kRegionMagic) return Status::error("not a region of a build in workers");
  r.array(m.globalOf);
  const bool isFloat = r.scalar() != 0;
  r.scalar();  // heights: the arrays say it
  if (isFloat) {
    ReallocArray<float> xy = r.reallocArray<float>(), z = r.reallocArray<float>();
    m.coordinates = Coordinates::adopt(std::move(xy), std::move(z));
  } else {
    ReallocArray<double> xy = r.reallocArray<double>(), z = r.reallocArray<double>();
    m.coordinates = Coordinates::adopt(std::move(xy), std::move(z));
  }
  r.array(m.locked);
  m.callerCount = static_cast<uint32_t>(r.scalar());
  r.array(m.callerOf);
  r.array(m.corners);
  r.array(m.makers);
  r.array(m.noTwin);
  m.ownedTriangles = static_cast<uint32_t>(r.scalar());
  r.array(m.pointVertex);
  r.array(m.pointTriangle);
  r.array(m.pointError);
  r.array(m.price);
  r.array(m.reach);
  const bool consistent = r.ok() && m.corners.size() == 3 * m.makers.size() && m.noTwin.size() == m.makers.size() &&
                          m.locked.size() == m.globalOf.size() && m.coordinates.size() == m.globalOf.size() &&
                          m.ownedTriangles <= m.makers.size() && m.pointTriangle.size() == m.pointVertex.size() &&
                          m.pointError.size() == m.pointVertex.size() &&
                          (m.reach.empty() || m.reach.size() == m.globalOf.size());
  return consistent ? Status::success() : Status::error("a region of a build in workers arrived damaged");
}

std::vector<uint8_t> serializeParts(const MeshParts& p) {
  return written([&](Writer& w) {
    w.scalar(kPartsMagic);
    w.array(p.corners);
    w.array(p.makers);
    w.array(p.noTwin);
    w.array(p.pointVertex);
    w.array(p.pointTriangle);
    w.array(p.pointError);
    w.array(p.priceVertex);
    w.array(p.price);
    w.array(p.reachVertex);
    w.array(p.reach);
  });
}

Status deserializeParts(const uint8_t* bytes, size_t size, MeshParts& p) {
  Reader r(bytes, size);
  if (r.scalar() != kPartsMagic) return Status::error("not the parts of a build in workers");
  r.array(p.corners);
  r.array(p.makers);
  r.array(p.noTwin);
  r.array(p.pointVertex);
  r.array(p.pointTriangle);
  r.array(p.pointError);
  r.array(p.priceVertex);
  r.array(p.price);
  r.array(p.reachVertex);
  r.array(p.reach);
  const bool consistent = r.ok() && p.corners.size() == 3 * p.makers.size() && p.noTwin.size() == p.makers.size() &&
                          p.pointTriangle.size() == p.pointVertex.size() &&
                          p.pointError.size() == p.pointVertex.size() && p.price.size() == p.priceVertex.size() &&
                          p.reach.size() == p.reachVertex.size();
  return consistent ? Status::success() : Status::error("the parts of a build in workers arrived damaged");
}

}  // namespace rlod
