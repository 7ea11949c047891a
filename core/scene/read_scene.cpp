// The top level of a case file: known tables only, each read by its
// descriptors in the case's dimension (found first, from case.dimension or
// tank.size), with that dimension's defaults.
#include "scene/read_scene.hpp"

#include <algorithm>
#include <optional>
#include <type_traits>
#include <vector>

#include "scene/case_dimension.hpp"
#include "scene/case_file.hpp"
#include "scene/parameters.hpp"
#include "scene/read_params.hpp"
#include "scene/read_value.hpp"

namespace flotsam {
namespace {

template <class M>
struct is_vector : std::false_type {};
template <class T>
struct is_vector<std::vector<T>> : std::true_type {};
template <class M>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

// Top-level keys must be the known tables.
void check_tables(const toml::table& root, const LoadContext& ctx) {
  std::vector<std::string_view> names;
  for (const TableSchema& t : case_schema()) names.push_back(t.info.name);
  for (const auto& [k, v] : root) {
    if (std::find(names.begin(), names.end(), k.str()) != names.end()) continue;
    const bool table = v.is_table() || v.is_array();
    const std::string key(k.str());
    ctx.fail(ctx.where(k, v), key,
             (table ? "unknown table '" : "unknown key '") + key + "'" +
                 unknown_key_hint(k.str(), names, !table));
  }
}

// A single table: absent means all defaults.
template <class T>
void read_single(const toml::node* node, const TableInfo& info, T& out,
                 std::span<const Param<T>> params, LoadContext& ctx, const CaseDimension& dim) {
  const std::string name(info.name);
  if (node != nullptr && !node->is_table()) {
    ctx.fail(ctx.where(*node), name, "expected a table [" + name + "], got " + type_name(*node));
  }
  read_params(node != nullptr ? node->as_table() : nullptr, bind(out, params), name,
              "[" + name + "]", ctx, dim);
}

// An array of tables; elements are named by their name key where they have one.
template <class T>
void read_array(const toml::node* node, const TableInfo& info, std::vector<T>& out,
                std::span<const Param<T>> params, LoadContext& ctx, const CaseDimension& dim) {
  out.clear();
  if (node == nullptr) return;
  const std::string name(info.name);
  const toml::array* array = node->as_array();
  const bool tables = array != nullptr && std::all_of(array->begin(), array->end(),
                                                      [](const toml::node& n) { return n.is_table(); });
  if (!tables) {
    ctx.fail(ctx.where(*node), name,
             "expected an array of tables ([[" + name + "]] sections), got " + type_name(*node));
  }
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::table& element = *array->get(i)->as_table();
    const toml::node* name_node = element.get("name");
    const std::string element_name =
        name_node != nullptr && name_node->is_string() ? name_node->as_string()->get() : "";
    T& item = out.emplace_back();
    read_params(&element, bind(item, params), element_path(name, i, element_name),
                "[[" + name + "]]", ctx, dim);
    if constexpr (requires { item.source_location; }) {
      item.source_location = ctx.where(element).str();
    }
  }
}

}  // namespace

Scene read_scene(const toml::table& root, LoadContext& ctx, const std::function<void(Scene&)>& before_fluid) {
  check_tables(root, ctx);
  const CaseDimension dim = find_dimension(root, ctx);
  Scene scene = make_scene(dim.value);  // gravity down the last axis unless given
  // Every table but [fluid], then [fluid] over what before_fluid put there
  const auto read_table = [&](const TableInfo& info, auto& member, auto params) {
    using M = std::remove_cvref_t<decltype(member)>;
    const toml::node* node = root.get(info.name);
    if constexpr (is_vector<M>::value) {
      read_array(node, info, member, params, ctx, dim);
    } else if constexpr (is_optional<M>::value) {
      member.reset();
      if (node != nullptr) read_single(node, info, member.emplace(), params, ctx, dim);
    } else {
      read_single(node, info, member, params, ctx, dim);
    }
  };
  // Errors in file order, as when [fluid] was read in its place: [fluid] into
  // a scratch copy over the plain defaults there; its error, if any, is the
  // one to report when a later table fails too, and is dropped when the
  // kind's defaults resolve it (nu written, the model left to a paddle)
  std::optional<CaseError> fluid_error;
  for_each_table(scene, [&](const TableInfo& info, auto& member, auto params) {
    if (info.name == "fluid") {
      auto scratch = member;
      try {
        read_table(info, scratch, params);
      } catch (const CaseError& e) {
        fluid_error = e;
      }
      return;
    }
    try {
      read_table(info, member, params);
    } catch (const CaseError&) {
      if (fluid_error) throw *fluid_error;
      throw;
    }
  });
  if (before_fluid) before_fluid(scene);
  for_each_table(scene, [&](const TableInfo& info, auto& member, auto params) {
    if (info.name == "fluid") read_table(info, member, params);
  });
  return scene;
}

}  // namespace flotsam
