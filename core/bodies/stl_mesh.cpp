#include "bodies/stl_mesh.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>

namespace flotsam {

namespace {

using Corners = std::array<Vec3d, 3>;  // one triangle as the file gives it

constexpr std::size_t kHeaderBytes = 84;  // binary STL: 80-byte header + uint32 triangle count
constexpr std::size_t kFacetBytes = 50;   // normal, 3 corners (12 float32) + uint16 attribute

[[noreturn]] void fail(const std::string& name, const std::string& what) { throw StlError(name + ": " + what); }

std::string point_text(const Vec3d& p) {
  std::ostringstream s;
  s.precision(9);
  s << '(' << p[0] << ", " << p[1] << ", " << p[2] << ')';
  return s.str();
}

// --- binary --------------------------------------------------------------------

std::uint32_t little_u32(const char* b) {
  const auto u = [&](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(b[i])); };
  return u(0) | u(1) << 8 | u(2) << 16 | u(3) << 24;
}

// The triangles of a binary STL whose size has been checked against its count.
std::vector<Corners> parse_binary(std::string_view bytes, std::uint32_t count) {
  std::vector<Corners> out(count);
  for (std::uint32_t t = 0; t < count; ++t) {
    const char* facet = bytes.data() + kHeaderBytes + std::size_t{t} * kFacetBytes;
    for (int c = 0; c < 3; ++c) {
      for (int d = 0; d < 3; ++d) {
        const char* at = facet + 12 + 12 * c + 4 * d;  // after the normal, which is not used
        out[t][c][d] = static_cast<double>(std::bit_cast<float>(little_u32(at)));
      }
    }
  }
  return out;
}

// --- ASCII ---------------------------------------------------------------------

// Whitespace-separated words of an ASCII STL, with their line for messages.
class Words {
 public:
  Words(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string_view next() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !is_space(text_[pos_])) ++pos_;
    return text_.substr(start, pos_ - start);
  }
  void skip_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
  }
  // The next word, which must be `keyword` (any case).
  void expect(std::string_view keyword) {
    const std::size_t line = line_;
    const std::string_view w = next();
    if (!same_word(w, keyword)) fail_at(line, "expected '" + std::string(keyword) + "', found " + quoted(w) + ending());
  }
  double number() {
    const std::size_t line = line_;
    const std::string_view w = next();
    double v = 0;
    const char* first = w.data();
    if (!w.empty() && w[0] == '+') ++first;  // from_chars takes no leading '+'
    const auto [end, ec] = std::from_chars(first, w.data() + w.size(), v);
    if (w.empty() || ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v))
      fail_at(line, "expected a finite number, found " + quoted(w) + ending());
    return v;
  }
  [[noreturn]] void fail_at(std::size_t line, const std::string& what) const {
    fail(name_, "ASCII STL, line " + std::to_string(line) + ": " + what);
  }
  std::size_t line() const { return line_; }
  // A hint when the word just read was the file's last: it was cut short.
  std::string ending() { return !at_end() ? "" : " at the end of the file (truncated?)"; }

  static bool same_word(std::string_view a, std::string_view b) {
    return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
             return (x >= 'A' && x <= 'Z' ? x - 'A' + 'a' : x) == y;
           });
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v'; }
  void skip_space() {
    while (pos_ < text_.size() && is_space(text_[pos_])) {
      if (text_[pos_] == '\n') ++line_;
      ++pos_;
    }
  }
  static std::string quoted(std::string_view w) {
    if (w.empty()) return "nothing";
    std::string s(w.substr(0, 40));
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
    return "'" + s + (w.size() > 40 ? "...'" : "'");
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t pos_ = 0, line_ = 1;
};

// solid NAME (facet normal n n n  outer loop  vertex x y z (x3)  endloop endfacet)*
// endsolid [NAME], possibly several solids one after another (all kept).
std::vector<Corners> parse_ascii(std::string_view text, const std::string& name) {
  Words words(text, name);
  std::vector<Corners> out;
  while (!words.at_end()) {
    words.expect("solid");
    words.skip_line();  // the solid's name
    for (;;) {
      const std::size_t line = words.line();
      const std::string_view w = words.next();
      if (Words::same_word(w, "endsolid")) {
        words.skip_line();
        break;
      }
      if (!Words::same_word(w, "facet"))
        words.fail_at(line, w.empty() ? "the file ends before 'endsolid' (truncated?)"
                                      : "expected 'facet' or 'endsolid', found '" + std::string(w.substr(0, 40)) + "'");
      words.expect("normal");
      for (int d = 0; d < 3; ++d) words.number();  // the normal is not used: the corners' order gives it
      words.expect("outer");
      words.expect("loop");
      Corners c{};
      for (auto& corner : c) {
        words.expect("vertex");
        for (double& x : corner) x = words.number();
      }
      words.expect("endloop");
      words.expect("endfacet");
      out.push_back(c);
    }
  }
  return out;
}

// --- which format --------------------------------------------------------------

bool begins_with_solid(std::string_view bytes) {
  std::size_t i = 0;
  while (i < bytes.size() && (bytes[i] == ' ' || bytes[i] == '\t' || bytes[i] == '\r' || bytes[i] == '\n')) ++i;
  return Words::same_word(bytes.substr(i, 5), "solid");
}

// Binary when the size is exactly 84 + 50 n for the header's n (even if the
// header begins "solid", as some exporters write it); otherwise ASCII when it
// begins "solid"; otherwise not STL.
std::vector<Corners> parse_triangles(std::string_view bytes, const std::string& name) {
  if (bytes.empty()) fail(name, "the file is empty (0 bytes)");
  const bool solid = begins_with_solid(bytes);
  std::string binary_size_note;
  if (bytes.size() >= kHeaderBytes) {
    const std::uint32_t count = little_u32(bytes.data() + 80);
    const std::uint64_t expected = kHeaderBytes + std::uint64_t{count} * kFacetBytes;
    if (bytes.size() == expected) return parse_binary(bytes, count);
    binary_size_note = "as binary STL its header says " + std::to_string(count) + " triangles, which take 84 + 50 x " +
                       std::to_string(count) + " = " + std::to_string(expected) + " bytes, but the file has " +
                       std::to_string(bytes.size());
  }
  if (solid) {
    try {
      return parse_ascii(bytes, name);
    } catch (const StlError& e) {
      if (binary_size_note.empty()) throw;
      throw StlError(std::string(e.what()) + " (nor is it binary: " + binary_size_note + ")");
    }
  }
  if (bytes.size() < kHeaderBytes)
    fail(name, "not an STL file: " + std::to_string(bytes.size()) +
                   " bytes that neither begin with 'solid' (ASCII STL) nor make up the 84-byte header of a binary STL");
  fail(name, "not an STL file, or a truncated or damaged binary one: it does not begin with 'solid' (ASCII), and " +
                 binary_size_note);
}

// --- welding and checks -----------------------------------------------------------

struct PointHash {
  std::size_t operator()(const Vec3d& p) const {
    std::size_t h = 0;
    for (double x : p) h = h * 1000003u ^ std::hash<std::uint64_t>{}(std::bit_cast<std::uint64_t>(x));
    return h;
  }
};

Vec3d sub(const Vec3d& a, const Vec3d& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3d cross(const Vec3d& a, const Vec3d& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3d& a, const Vec3d& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Exactly equal corners become one vertex (-0 and +0 are equal).
TriangleMesh weld(const std::vector<Corners>& soup, const std::string& name) {
  TriangleMesh mesh;
  std::unordered_map<Vec3d, std::uint32_t, PointHash> index;
  index.reserve(soup.size() * 2);  // soup's size is bounded by the file's
  mesh.triangles.reserve(soup.size());
  for (std::size_t t = 0; t < soup.size(); ++t) {
    std::array<std::uint32_t, 3> tri{};
    for (int c = 0; c < 3; ++c) {
      Vec3d p = soup[t][c];
      for (double& x : p) {
        if (!std::isfinite(x)) fail(name, "triangle " + std::to_string(t + 1) + " has a coordinate that is not a finite number");
        x += 0.0;  // -0 -> +0
      }
      const auto [it, added] = index.try_emplace(p, static_cast<std::uint32_t>(mesh.vertices.size()));
      if (added) mesh.vertices.push_back(p);
      tri[c] = it->second;
    }
    mesh.triangles.push_back(tri);
  }
  return mesh;
}

// Zero-area triangles: two corners the same point, or all three on a line
// (twice the area at most 1e-12 of the longest edge squared).
void check_areas(const TriangleMesh& mesh, const std::string& name) {
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& [i, j, k] = mesh.triangles[t];
    const Vec3d &a = mesh.vertices[i], &b = mesh.vertices[j], &c = mesh.vertices[k];
    const Vec3d n = cross(sub(b, a), sub(c, a));
    const double longest = std::max({dot(sub(b, a), sub(b, a)), dot(sub(c, b), sub(c, b)), dot(sub(a, c), sub(a, c))});
    if (i == j || j == k || k == i || std::sqrt(dot(n, n)) <= 1e-12 * longest)
      fail(name, "triangle " + std::to_string(t + 1) + " of " + std::to_string(mesh.triangles.size()) +
                     " is degenerate (zero area): corners " + point_text(a) + ", " + point_text(b) + ", " +
                     point_text(c));
  }
}

// Every edge in exactly two triangles (closed), run in opposite directions by
// them (consistently oriented).
void check_edges(const TriangleMesh& mesh, const std::string& name) {
  struct Use {
    std::uint32_t lo, hi, triangle;
    bool forward;  // the triangle runs it lo -> hi
  };
  std::vector<Use> uses;
  uses.reserve(3 * mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t a = mesh.triangles[t][e], b = mesh.triangles[t][(e + 1) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t), a < b});
    }
  }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.triangle < y.triangle;
  });
  std::size_t open = 0, shared = 0, same_way = 0;
  const Use *first_open = nullptr, *first_shared = nullptr, *first_same = nullptr;
  for (std::size_t g = 0; g < uses.size();) {
    std::size_t e = g + 1;
    while (e < uses.size() && uses[e].lo == uses[g].lo && uses[e].hi == uses[g].hi) ++e;
    if (e - g == 1) {
      if (open++ == 0) first_open = &uses[g];
    } else if (e - g > 2) {
      if (shared++ == 0) first_shared = &uses[g];
    } else if (uses[g].forward == uses[g + 1].forward) {
      if (same_way++ == 0) first_same = &uses[g];
    }
    g = e;
  }
  const auto edge = [&](const Use* u) {
    return point_text(mesh.vertices[u->lo]) + "-" + point_text(mesh.vertices[u->hi]);
  };
  if (open > 0)
    fail(name, "the mesh is not closed: " + std::to_string(open) + " open edge" + (open > 1 ? "s" : "") +
                   " (used by one triangle only), e.g. " + edge(first_open) + " of triangle " +
                   std::to_string(first_open->triangle + 1) + "; a body's hull must be a closed surface");
  if (shared > 0)
    fail(name, "the mesh is not a closed surface: " + std::to_string(shared) + " edge" + (shared > 1 ? "s" : "") +
                   " shared by more than two triangles, e.g. " + edge(first_shared) + " of triangle " +
                   std::to_string(first_shared->triangle + 1));
  if (same_way > 0)
    fail(name, "inconsistent orientation: " + std::to_string(same_way) + " edge" + (same_way > 1 ? "s" : "") +
                   " run the same way by both their triangles, e.g. " + edge(first_same) + " by triangles " +
                   std::to_string(first_same[0].triangle + 1) + " and " + std::to_string(first_same[1].triangle + 1) +
                   " (some triangles' corners are in the wrong order)");
}

// Signed volume, sum over triangles of a . (b x c) / 6 (the divergence
// theorem; Eberly 2002, "Polyhedral Mass Properties (Revisited)"): positive
// for outward normals. Negative: turned inside out, with a note.
void check_volume(TriangleMesh& mesh, const std::string& name) {
  double volume = 0;
  Vec3d lo = mesh.vertices[0], hi = mesh.vertices[0];
  for (const Vec3d& p : mesh.vertices) {
    for (int d = 0; d < 3; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  for (const auto& [i, j, k] : mesh.triangles)
    volume += dot(mesh.vertices[i], cross(mesh.vertices[j], mesh.vertices[k])) / 6.0;
  const double size = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  if (!(std::abs(volume) > 1e-12 * size * size * size))
    fail(name, "the mesh encloses no volume (" + std::to_string(volume) + " m^3)");
  if (volume < 0) {
    for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
    std::ostringstream s;
    s << name << ": the triangles' normals pointed inwards (signed volume " << volume
      << " m^3); the mesh was turned inside out";
    mesh.notes.push_back(s.str());
  }
}

}  // namespace

TriangleMesh parse_stl(std::string_view bytes, const std::string& name) {
  const std::vector<Corners> soup = parse_triangles(bytes, name);
  if (soup.empty()) fail(name, "the STL file has no triangles");
  if (soup.size() > std::numeric_limits<std::uint32_t>::max() / 3) fail(name, "too many triangles");
  TriangleMesh mesh = weld(soup, name);
  check_areas(mesh, name);
  check_edges(mesh, name);
  check_volume(mesh, name);
  return mesh;
}

TriangleMesh read_stl(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) fail(name, "no such file");
  if (!std::filesystem::is_regular_file(file, ec)) fail(name, "not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) fail(name, "cannot read its size: " + ec.message());
  std::ifstream in(file, std::ios::binary);
  if (!in) fail(name, "cannot be opened for reading");
  std::string bytes(size, '\0');  // the file's own size, not a header's claim
  in.read(bytes.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uintmax_t>(in.gcount()) != size) fail(name, "could not read all its bytes");
  return parse_stl(bytes, name);
}

}  // namespace flotsam
