// One value per kind: number, integer, boolean, string, enumeration, vec2
// (a spatial one with as many components as the case has dimensions), flags,
// vec2_list. Errors say what was expected and what was found.
#include "scene/read_value.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "scene/nearest_key.hpp"
#include "scene/text_format.hpp"

namespace flotsam {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "a table";
    case toml::node_type::array: return "an array";
    case toml::node_type::string: return "a string";
    case toml::node_type::integer: return "an integer";
    case toml::node_type::floating_point: return "a number";
    case toml::node_type::boolean: return "a boolean";
    case toml::node_type::date: return "a date";
    case toml::node_type::time: return "a time";
    case toml::node_type::date_time: return "a date-time";
    case toml::node_type::none: break;
  }
  return "nothing";
}

namespace {

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

// Reading state for one key: where errors go and what is expected.
struct Reader {
  const ParamMeta& meta;
  const std::string& key;
  const LoadContext& ctx;
  const CaseDimension& dim;

  [[noreturn]] void fail(const toml::node& at, const std::string& message) const {
    ctx.fail(ctx.where(at), key, message);
  }
  [[noreturn]] void wrong_type(const toml::node& at, const std::string& expected) const {
    fail(at, "expected " + expected + ", got " + type_name(at));
  }

  // A finite number (integers accepted) within the range.
  double number(const toml::node& n) const {
    double v = 0.0;
    if (const auto* i = n.as_integer()) {
      v = static_cast<double>(i->get());
    } else if (const auto* f = n.as_floating_point()) {
      v = f->get();
    } else {
      wrong_type(n, "a number");
    }
    if (!std::isfinite(v)) fail(n, "expected a finite number, got " + format_number(v));
    in_range(n, v);
    return v;
  }

  void in_range(const toml::node& n, double v) const {
    if (!meta.range.contains(v)) {
      fail(n, "expected a value " + describe_range(meta.range) + ", got " + format_number(v));
    }
  }

  int integer(const toml::node& n) const {
    const auto* i = n.as_integer();
    if (i == nullptr) wrong_type(n, "an integer");
    const std::int64_t v = i->get();
    if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max()) {
      fail(n, "expected an integer that fits in 32 bits, got " + std::to_string(v));
    }
    in_range(n, static_cast<double>(v));
    return static_cast<int>(v);
  }

  bool boolean(const toml::node& n) const {
    const auto* b = n.as_boolean();
    if (b == nullptr) wrong_type(n, "true or false");
    return b->get();
  }

  std::string string(const toml::node& n) const {
    const auto* s = n.as_string();
    if (s == nullptr) wrong_type(n, "a string");
    return s->get();
  }

  // The names of meta.choices that belong to this case's dimension.
  std::vector<std::string_view> choices() const {
    std::vector<std::string_view> out;
    for (std::size_t i = 0; i < meta.choices.size(); ++i) {
      if (choice_in_dimension(meta, i, dim.value)) out.push_back(meta.choices[i]);
    }
    return out;
  }

  // Index of a name in meta.choices, with a suggestion when it is not there
  // and the dimension it is for when it is not this case's.
  int choice(const toml::node& n) const {
    const std::vector<std::string_view> allowed = choices();
    const auto* s = n.as_string();
    if (s == nullptr) wrong_type(n, "a string, one of " + quoted_list(allowed));
    const std::string& name = s->get();
    const auto it = std::find(meta.choices.begin(), meta.choices.end(), name);
    if (it == meta.choices.end()) {
      std::string message = "expected one of " + quoted_list(allowed) + ", got \"" + name + '"';
      if (const auto near = nearest_key(name, allowed)) {
        message += "; did you mean '" + std::string(*near) + "'?";
      }
      fail(n, message);
    }
    const auto i = static_cast<std::size_t>(it - meta.choices.begin());
    if (!choice_in_dimension(meta, i, dim.value)) {
      fail(n, "\"" + name + "\" is for " + (dim.value == 3 ? "2D" : "3D") + " cases only, but " +
                  dim.this_case() + "; expected one of " + quoted_list(allowed));
    }
    return static_cast<int>(i);
  }

  const toml::array& array(const toml::node& n, const std::string& expected) const {
    const auto* a = n.as_array();
    if (a == nullptr) wrong_type(n, expected);
    return *a;
  }

  Vec2d vec2(const toml::node& n) const {
    const toml::array& a = array(n, "an array of 2 numbers [x, y]");
    if (a.size() != 2) {
      fail(n, "expected an array of 2 numbers [x, y], got an array of " +
                  std::to_string(a.size()) + (a.size() == 1 ? " element" : " elements"));
    }
    return {number(a[0]), number(a[1])};
  }

  // A spatial vector: as many components as the case has dimensions (z = 0 in 2D).
  Vec3d vector(const toml::node& n) const {
    const std::string expected =
        dim.value == 3 ? "an array of 3 numbers [x, y, z]" : "an array of 2 numbers [x, y]";
    const toml::array& a = array(n, expected);
    const std::size_t count = a.size();
    if (count != static_cast<std::size_t>(dim.value)) {
      if (!dim.reason.empty() && (count == 2 || count == 3)) {
        fail(n, key + " has " + std::to_string(count) + " components but " + dim.this_case());
      }
      fail(n, "expected " + expected + ", got an array of " + std::to_string(count) +
                  (count == 1 ? " element" : " elements"));
    }
    Vec3d v{0.0, 0.0, 0.0};
    for (std::size_t i = 0; i < count; ++i) v[i] = number(a[i]);
    return v;
  }

  // Flags: listed names are true, the others false.
  void flags(const toml::node& n, std::span<bool> out) const {
    const toml::array& a = array(n, "an array of names from " + quoted_list(meta.choices));
    std::fill(out.begin(), out.end(), false);
    for (const toml::node& element : a) {
      const auto i = static_cast<std::size_t>(choice(element));
      if (out[i]) fail(element, "\"" + std::string(meta.choices[i]) + "\" is listed twice");
      out[i] = true;
    }
  }

  std::vector<Vec2d> vec2_list(const toml::node& n) const {
    const toml::array& a = array(n, "an array of [x, y] points");
    std::vector<Vec2d> out;
    for (const toml::node& element : a) out.push_back(vec2(element));
    return out;
  }
};

}  // namespace

void read_value(const toml::node& node, const ParamMeta& meta, const FieldRef& ref,
                const std::string& key, const LoadContext& ctx, const CaseDimension& dim) {
  const Reader r{meta, key, ctx, dim};
  std::visit(overloaded{
                 [&](double* p) { *p = r.number(node); },
                 [&](std::optional<double>* p) { *p = r.number(node); },
                 [&](int* p) { *p = r.integer(node); },
                 [&](bool* p) { *p = r.boolean(node); },
                 [&](std::string* p) { *p = r.string(node); },
                 [&](const EnumRef& e) { e.assign(r.choice(node)); },
                 [&](Vec2d* p) { *p = r.vec2(node); },
                 [&](std::optional<Vec2d>* p) { *p = r.vec2(node); },
                 [&](Vec3d* p) { *p = r.vector(node); },
                 [&](std::optional<Vec3d>* p) { *p = r.vector(node); },
                 [&](std::span<bool> flags) { r.flags(node, flags); },
                 [&](std::vector<Vec2d>* p) { *p = r.vec2_list(node); },
             },
             ref);
}

}  // namespace flotsam
