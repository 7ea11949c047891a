// Number, string, range and kind formatting.
#include "scene/text_format.hpp"

#include <array>
#include <charconv>
#include <cstdio>

namespace flotsam {

// std::to_chars without a precision gives the shortest round-trip form.
std::string format_number(double v) {
  std::array<char, 64> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  if (ec != std::errc{}) return "?";
  return std::string(buf.data(), end);
}

std::string format_toml_float(double v) {
  std::string s = format_number(v);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // n: inf, nan
  return s;
}

// Escapes ", \ and control characters; everything else is written as is (UTF-8).
bool is_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto b = static_cast<unsigned char>(s[i]);
    std::size_t extra = 0;
    unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
    if (b < 0x80) {
      ++i;
      continue;
    } else if (b >= 0xC2 && b <= 0xDF) {
      extra = 1;
    } else if (b >= 0xE0 && b <= 0xEF) {
      extra = 2;
      if (b == 0xE0) lo = 0xA0;  // no overlong forms
      if (b == 0xED) hi = 0x9F;  // no surrogates
    } else if (b >= 0xF0 && b <= 0xF4) {
      extra = 3;
      if (b == 0xF0) lo = 0x90;  // no overlong forms
      if (b == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
    } else {
      return false;  // a continuation byte first, C0, C1, F5..FF
    }
    if (extra > s.size() - 1 - i) return false;  // cut short
    for (std::size_t k = 1; k <= extra; ++k) {
      const auto c = static_cast<unsigned char>(s[i + k]);
      if (c < (k == 1 ? lo : 0x80) || c > (k == 1 ? hi : 0xBF)) return false;
    }
    i += extra + 1;
  }
  return true;
}

std::string quote_toml(std::string_view s) {
  std::string out = "\"";
  for (const char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\t': out += "\\t"; break;
      case '\n': out += "\\n"; break;
      case '\f': out += "\\f"; break;
      case '\r': out += "\\r"; break;
      default: {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 || u == 0x7f) {
          std::array<char, 8> buf{};
          std::snprintf(buf.data(), buf.size(), "\\u%04X", static_cast<unsigned>(u));
          out += buf.data();
        } else {
          out += c;
        }
      }
    }
  }
  return out + "\"";
}

std::string quoted_list(std::span<const std::string_view> names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ", ";
    out += '"' + std::string(names[i]) + '"';
  }
  return out;
}

std::string describe_range(const Range& r) {
  const bool has_min = r.min != -std::numeric_limits<double>::infinity();
  const bool has_max = r.max != std::numeric_limits<double>::infinity();
  if (has_min && has_max) {
    return std::string("in ") + (r.min_open ? "(" : "[") + format_number(r.min) + ", " +
           format_number(r.max) + (r.max_open ? ")" : "]");
  }
  if (has_min) return std::string(r.min_open ? "> " : ">= ") + format_number(r.min);
  if (has_max) return std::string(r.max_open ? "< " : "<= ") + format_number(r.max);
  return "";
}

std::string describe_kind(const ParamMeta& p, int dimension) {
  switch (p.kind) {
    case ParamKind::number: return "a number";
    case ParamKind::integer: return "an integer";
    case ParamKind::boolean: return "true or false";
    case ParamKind::string: return "a string";
    case ParamKind::enumeration: return "one of " + quoted_list(p.choices);
    case ParamKind::vec2:
      if (!p.spatial || dimension == 2) return "an array of 2 numbers";
      if (dimension == 3) return "an array of 3 numbers";
      return "an array of 2 (2D) or 3 (3D) numbers";
    case ParamKind::flags: return "an array of names from " + quoted_list(p.choices);
    case ParamKind::vec2_list: return "an array of [x, y] points";
  }
  return "a value";
}

}  // namespace flotsam
