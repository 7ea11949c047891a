// The case's dimension: [case] dimension if given, else the length of [tank] size.
#include "scene/case_dimension.hpp"

#include <cstdint>
#include <optional>

namespace flotsam {

std::string CaseDimension::this_case() const {
  std::string out = "this case is " + name();
  if (!reason.empty()) out += " (" + reason + ")";
  return out;
}

namespace {

// root[table][key], or null.
const toml::node* find_key(const toml::table& root, std::string_view table, std::string_view key) {
  const toml::node* t = root.get(table);
  if (t == nullptr || !t->is_table()) return nullptr;
  return t->as_table()->get(key);
}

}  // namespace

CaseDimension find_dimension(const toml::table& root, const LoadContext& ctx) {
  // [case] dimension, when it is one of the values it may take
  std::optional<int> declared;
  if (const toml::node* n = find_key(root, "case", "dimension"); n != nullptr && n->is_integer()) {
    const std::int64_t v = n->as_integer()->get();
    if (v == 2 || v == 3) declared = static_cast<int>(v);
  }
  // The number of components of tank.size, when it is 2 or 3
  std::optional<int> counted;
  const toml::node* size = find_key(root, "tank", "size");
  if (size != nullptr && size->is_array()) {
    const std::size_t n = size->as_array()->size();
    if (n == 2 || n == 3) counted = static_cast<int>(n);
  }
  if (declared && counted && *declared != *counted) {
    ctx.fail(ctx.where(*size), "tank.size",
             "tank.size has " + std::to_string(*counted) + " components but case.dimension = " +
                 std::to_string(*declared) + "; give tank.size " + std::to_string(*declared) +
                 " components or change case.dimension");
  }
  if (declared) return {*declared, "case.dimension = " + std::to_string(*declared)};
  if (counted) return {*counted, "tank.size has " + std::to_string(*counted)};
  return {};
}

}  // namespace flotsam
