#include "marching_tetrahedra.hpp"

#include <array>
#include <cmath>

namespace flotsam::render {

namespace {

// Cell corner c: bit 0 +x, bit 1 +y, bit 2 +z. The six tetrahedra of a cell
// round its diagonal 0-7 (Kuhn 1960), each a path 0 -> a -> b -> 7 along edges.
constexpr std::array<std::array<int, 4>, 6> kTetrahedra{{
    {0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7}, {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}}};

// One lattice point's data for the crossing points
struct Corner {
  std::array<double, 3> x;     // m
  double s = 0.0, f = 0.0;     // S and F
  std::array<double, 3> grad;  // grad S, 1/m
};

class Extractor {
 public:
  Extractor(const VolumeGrid& g, const VolumeSplat& v, double iso) : g_(g), v_(v), iso_(iso) {}

  std::vector<float> run() {
    for (int k = 0; k + 1 < g_.n[2]; ++k)
      for (int j = 0; j + 1 < g_.n[1]; ++j)
        for (int i = 0; i + 1 < g_.n[0]; ++i) cell(i, j, k);
    return std::move(out_);
  }

 private:
  double s(int i, int j, int k) const { return v_.kernel_sum[g_.index(i, j, k)]; }

  // Central differences inside, one-sided at the lattice's faces
  double derivative(int axis, int i, int j, int k) const {
    std::array<int, 3> lo{i, j, k}, hi{i, j, k};
    if (hi[axis] + 1 < g_.n[axis]) ++hi[axis];
    if (lo[axis] > 0) --lo[axis];
    if (hi[axis] == lo[axis]) return 0.0;
    return (s(hi[0], hi[1], hi[2]) - s(lo[0], lo[1], lo[2])) / ((hi[axis] - lo[axis]) * g_.step);
  }

  Corner corner(int i, int j, int k) const {
    const std::size_t q = g_.index(i, j, k);
    return {g_.point(i, j, k), v_.kernel_sum[q], v_.weighted[q],
            {derivative(0, i, j, k), derivative(1, i, j, k), derivative(2, i, j, k)}};
  }

  // The crossing point on the edge between `in` and `out` (either order),
  // always from the inside end, so that every tetrahedron on an edge gets the
  // same bits for it (no cracks)
  void emit(const Corner& p, const Corner& q) {
    const Corner& a = p.s >= iso_ ? p : q;
    const Corner& b = p.s >= iso_ ? q : p;
    const double t = (iso_ - a.s) / (b.s - a.s);
    std::array<double, 3> n{};
    double nn = 0.0;
    for (int c = 0; c < 3; ++c) {
      out_.push_back(static_cast<float>(a.x[c] + t * (b.x[c] - a.x[c])));
      n[c] = -(a.grad[c] + t * (b.grad[c] - a.grad[c]));
      nn += n[c] * n[c];
    }
    nn = nn > 0.0 ? 1.0 / std::sqrt(nn) : 0.0;
    for (int c = 0; c < 3; ++c) out_.push_back(static_cast<float>(n[c] * nn));
    out_.push_back(static_cast<float>((a.f + t * (b.f - a.f)) / iso_));  // F / S with S = iso
  }

  void cell(int i, int j, int k) {
    // Skip the cell unless iso lies between its corners' values
    std::array<double, 8> cs{};
    bool any_in = false, any_out = false;
    for (int c = 0; c < 8; ++c) {
      cs[c] = s(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
      (cs[c] >= iso_ ? any_in : any_out) = true;
    }
    if (!any_in || !any_out) return;
    std::array<Corner, 8> cn;
    for (int c = 0; c < 8; ++c) cn[c] = corner(i + (c & 1), j + ((c >> 1) & 1), k + ((c >> 2) & 1));
    for (const auto& tet : kTetrahedra) {
      std::array<int, 4> in{}, out{};
      int ni = 0, no = 0;
      for (const int c : tet) (cs[c] >= iso_ ? in[ni++] : out[no++]) = c;
      if (ni == 0 || no == 0) continue;
      if (ni == 1 || no == 1) {
        // One corner apart: the triangle across its three edges
        const int lone = ni == 1 ? in[0] : out[0];
        const std::array<int, 4>& rest = ni == 1 ? out : in;
        for (int e = 0; e < 3; ++e) emit(cn[lone], cn[rest[e]]);
      } else {
        // Two and two: the quad a-c, a-d, b-d, b-c as two triangles
        const Corner &a = cn[in[0]], &b = cn[in[1]], &c = cn[out[0]], &d = cn[out[1]];
        emit(a, c), emit(a, d), emit(b, d);
        emit(a, c), emit(b, d), emit(b, c);
      }
    }
  }

  const VolumeGrid& g_;
  const VolumeSplat& v_;
  double iso_;
  std::vector<float> out_;
};

}  // namespace

std::vector<float> marching_tetrahedra(const VolumeGrid& grid, const VolumeSplat& field, double iso) {
  return Extractor(grid, field, iso).run();
}

}  // namespace flotsam::render
