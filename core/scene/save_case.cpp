// Scene -> TOML text through the descriptors: every table in file order, each
// key of the scene's dimension that applies (optional ones only when set),
// with its unit and meaning as a comment. Vectors get as many components as
// the scene has dimensions. Numbers are written in their shortest exact form.
#include <algorithm>
#include <sstream>
#include <variant>

#include "scene/case_file.hpp"
#include "scene/parameters.hpp"
#include "scene/text_format.hpp"

namespace flotsam {
namespace {

template <class... F>
struct overloaded : F... {
  using F::operator()...;
};
template <class... F>
overloaded(F...) -> overloaded<F...>;

// Appends rather than "[" + ...: GCC 12 -O3 gives a false -Wrestrict on that.
std::string vec2_text(const Vec2d& v) {
  std::string out = "[";
  out += format_toml_float(v[0]);
  out += ", ";
  out += format_toml_float(v[1]);
  out += ']';
  return out;
}

// [x, y] in 2D, [x, y, z] in 3D.
std::string vector_text(const Vec3d& v, int dimension) {
  std::string out = "[";
  for (std::size_t i = 0; i < static_cast<std::size_t>(dimension); ++i) {
    if (i > 0) out += ", ";
    out += format_toml_float(v[i]);
  }
  out += ']';
  return out;
}

// The TOML text of a field's value; nullopt for an unset optional.
std::optional<std::string> value_text(const BoundParam& p, int dimension) {
  const ParamMeta& m = *p.meta;
  return std::visit(
      overloaded{
          [](double* v) -> std::optional<std::string> { return format_toml_float(*v); },
          [](std::optional<double>* v) -> std::optional<std::string> {
            if (!*v) return std::nullopt;
            return format_toml_float(**v);
          },
          [](int* v) -> std::optional<std::string> { return std::to_string(*v); },
          [](bool* v) -> std::optional<std::string> { return *v ? "true" : "false"; },
          [&](std::string* v) -> std::optional<std::string> {
            if (v->empty() && !m.required) return std::nullopt;  // an optional name left out (hinge.to)
            return quote_toml(*v);
          },
          [&](const EnumRef& e) -> std::optional<std::string> {
            const auto i = static_cast<std::size_t>(e.value());
            if (i >= m.choices.size()) return std::nullopt;
            return quote_toml(m.choices[i]);
          },
          [](Vec2d* v) -> std::optional<std::string> { return vec2_text(*v); },
          [](std::optional<Vec2d>* v) -> std::optional<std::string> {
            if (!*v) return std::nullopt;
            return vec2_text(**v);
          },
          [&](Vec3d* v) -> std::optional<std::string> { return vector_text(*v, dimension); },
          [&](std::optional<Vec3d>* v) -> std::optional<std::string> {
            if (!*v) return std::nullopt;
            return vector_text(**v, dimension);
          },
          [&](std::span<bool> flags) -> std::optional<std::string> {
            std::string out = "[";
            for (std::size_t i = 0; i < flags.size() && i < m.choices.size(); ++i) {
              if (!flags[i] || !choice_in_dimension(m, i, dimension)) continue;
              if (out.size() > 1) out += ", ";
              out += quote_toml(m.choices[i]);
            }
            return out + "]";
          },
          [](std::vector<Vec2d>* points) -> std::optional<std::string> {
            std::string out = "[";
            for (const Vec2d& q : *points) out += (out.size() > 1 ? ", " : "") + vec2_text(q);
            return out + "]";
          },
      },
      p.ref);
}

// "key = value" padded, then "# description (unit)".
void write_line(std::ostringstream& out, std::string_view key, const std::string& value,
                const ParamMeta* meta) {
  std::string line = std::string(key) + " = " + value;
  if (meta != nullptr) {
    line.resize(std::max<std::size_t>(line.size() + 2, 32), ' ');
    line += "# " + std::string(meta->description);
    if (!meta->unit.empty()) line += " (" + std::string(meta->unit) + ")";
  }
  out << line << '\n';
}

// One table's keys; an inline table (shape = { ... }) where its first key is.
void write_params(std::ostringstream& out, std::span<const BoundParam> params, int dimension) {
  std::vector<std::string_view> done_groups;
  for (const BoundParam& p : params) {
    if (!param_applies(params, p)) continue;
    const std::string_view group = key_group(p.meta->key);
    if (group.empty()) {
      if (const auto v = value_text(p, dimension)) write_line(out, p.meta->key, *v, p.meta);
      continue;
    }
    if (std::find(done_groups.begin(), done_groups.end(), group) != done_groups.end()) continue;
    done_groups.push_back(group);
    std::string inline_table;
    for (const BoundParam& q : params) {
      if (key_group(q.meta->key) != group || !param_applies(params, q)) continue;
      if (const auto v = value_text(q, dimension)) {
        inline_table += (inline_table.empty() ? "{ " : ", ") + std::string(key_leaf(q.meta->key)) +
                        " = " + *v;
      }
    }
    if (!inline_table.empty()) write_line(out, group, inline_table + " }", nullptr);
  }
}

template <class M>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};

}  // namespace

std::string save_case(const Scene& scene) {
  Scene copy = scene;  // descriptors bind to mutable objects
  std::ostringstream out;
  const int dimension = scene.dimension();
  out << (dimension == 3 ? "# Flotsam case file (SI units, z up, 3D)\n" : "# Flotsam case file (SI units, y up, 2D)\n");
  for_each_table(copy, [&](const TableInfo& info, auto& member, auto params) {
    using M = std::remove_cvref_t<decltype(member)>;
    const std::string name(info.name);
    if constexpr (is_vector<M>::value) {
      for (auto& item : member) {
        out << "\n[[" << name << "]]\n";
        write_params(out, bind(item, params, dimension), dimension);
      }
    } else if constexpr (requires { member.has_value(); }) {
      if (member) {
        out << "\n[" << name << "]\n";
        write_params(out, bind(*member, params, dimension), dimension);
      }
    } else {
      out << "\n[" << name << "]\n";
      write_params(out, bind(member, params, dimension), dimension);
    }
  });
  return out.str();
}

}  // namespace flotsam
