// Triangle soups for the STL tests (a box, an icosphere) and writers of
// binary and ASCII STL files from them.
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "bodies/stl_mesh.hpp"

namespace flotsam::test {

using Soup = std::vector<std::array<Vec3d, 3>>;

inline Vec3d minus(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline Vec3d crossed(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
inline double dotted(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Triangle abc with its corners ordered so that its normal points along `out`.
inline std::array<Vec3d, 3> facing(const Vec3d& a, const Vec3d& b, const Vec3d& c, const Vec3d& out) {
  if (dotted(crossed(minus(b, a), minus(c, a)), out) < 0) return {a, c, b};
  return {a, b, c};
}

// The box [lo, hi], 12 triangles with outward normals.
inline Soup box_soup(const Vec3d& lo, const Vec3d& hi) {
  const auto corner = [&](int n) { return Vec3d{n & 1 ? hi[0] : lo[0], n & 2 ? hi[1] : lo[1], n & 4 ? hi[2] : lo[2]}; };
  Soup s;
  for (int d = 0; d < 3; ++d) {
    for (int side = 0; side < 2; ++side) {
      // The face's four corners in order round it: bits d fixed, the other two in Gray order
      const int e = (d + 1) % 3, f = (d + 2) % 3, fixed = side << d;
      const Vec3d q0 = corner(fixed), q1 = corner(fixed | 1 << e), q2 = corner(fixed | 1 << e | 1 << f),
                  q3 = corner(fixed | 1 << f);
      Vec3d out{0, 0, 0};
      out[d] = side ? 1 : -1;
      s.push_back(facing(q0, q1, q2, out));
      s.push_back(facing(q0, q2, q3, out));
    }
  }
  return s;
}

// An icosahedron subdivided `levels` times (20 * 4^levels triangles), its
// vertices on the sphere of `radius` about the origin, outward normals.
inline Soup icosphere_soup(int levels, double radius) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3d> v{{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                       {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f{{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                                    {11, 10, 2}, {10, 7, 6}, {7, 1, 8},   {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                                    {3, 8, 9},  {4, 9, 5},  {2, 4, 11},  {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  const auto unit = [](Vec3d p) {
    const double n = std::sqrt(dotted(p, p));
    return Vec3d{p[0] / n, p[1] / n, p[2] / n};
  };
  for (Vec3d& p : v) p = unit(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> middle;  // one midpoint per edge, shared by its two triangles
    const auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      v.push_back(unit({v[a][0] + v[b][0], v[a][1] + v[b][1], v[a][2] + v[b][2]}));
      return middle[key] = static_cast<int>(v.size() - 1);
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& [a, b, c] : f) {
      const int ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      next.insert(next.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f = std::move(next);
  }
  Soup s;
  for (const auto& [a, b, c] : f) {
    const auto r = [&](int n) { return Vec3d{radius * v[n][0], radius * v[n][1], radius * v[n][2]}; };
    const Vec3d centre{r(a)[0] + r(b)[0] + r(c)[0], r(a)[1] + r(b)[1] + r(c)[1], r(a)[2] + r(b)[2] + r(c)[2]};
    s.push_back(facing(r(a), r(b), r(c), centre));
  }
  return s;
}

// Binary STL: 80-byte header (`header`, padded), count, 50 bytes a triangle
// (normal left zero, corners as float32, attribute 0), little-endian.
inline std::string binary_stl(const Soup& soup, const std::string& header = "flotsam test mesh") {
  std::string out(80, ' ');
  out.replace(0, std::min<std::size_t>(header.size(), 80), header.substr(0, 80));
  const auto put32 = [&](std::uint32_t u) {
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>(u >> (8 * i) & 0xff));
  };
  put32(static_cast<std::uint32_t>(soup.size()));
  for (const auto& t : soup) {
    for (int i = 0; i < 3; ++i) put32(0);
    for (const Vec3d& p : t)
      for (double x : p) put32(std::bit_cast<std::uint32_t>(static_cast<float>(x)));
    out.append(2, '\0');
  }
  return out;
}

// ASCII STL with 17 significant digits (doubles read back exactly).
inline std::string ascii_stl(const Soup& soup, const std::string& name = "test") {
  std::string out = "solid " + name + "\n";
  char line[128];
  for (const auto& t : soup) {
    out += "  facet normal 0 0 0\n    outer loop\n";
    for (const Vec3d& p : t) {
      std::snprintf(line, sizeof line, "      vertex %.17g %.17g %.17g\n", p[0], p[1], p[2]);
      out += line;
    }
    out += "    endloop\n  endfacet\n";
  }
  return out + "endsolid " + name + "\n";
}

inline void write_file(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

}  // namespace flotsam::test
