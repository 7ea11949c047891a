// Table-level reading: unknown keys, values, required keys, selector rules.
#include "scene/read_params.hpp"

#include <algorithm>
#include <vector>

#include "scene/nearest_key.hpp"
#include "scene/read_value.hpp"
#include "scene/text_format.hpp"

namespace flotsam {

// A close match first; else another table that has this key; else the list.
std::string unknown_key_hint(std::string_view leaf, std::span<const std::string_view> candidates,
                             bool elsewhere_first) {
  if (elsewhere_first || !nearest_key(leaf, candidates)) {
    for (const TableSchema& table : case_schema()) {
      if (table.find(leaf) != nullptr) {
        const bool array = table.form == TableForm::array;
        return "; '" + std::string(leaf) + "' belongs in " + (array ? "[[" : "[") +
               std::string(table.info.name) + (array ? "]]" : "]");
      }
    }
  }
  return suggestion(leaf, candidates);
}

namespace {

// A key and its value inside a table, or nulls.
struct Entry {
  const toml::key* key = nullptr;
  const toml::node* value = nullptr;
};

Entry find_entry(const toml::table* table, std::string_view key) {
  if (table == nullptr) return {};
  const auto it = table->find(key);
  if (it == table->end()) return {};
  return {&it->first, &it->second};
}

// The value of "leaf" or "group.leaf" (group an inline table).
Entry lookup(const toml::table* table, std::string_view key) {
  const std::string_view group = key_group(key);
  if (group.empty()) return find_entry(table, key);
  const Entry sub = find_entry(table, group);
  return sub.value == nullptr ? Entry{} : find_entry(sub.value->as_table(), key_leaf(key));
}

std::string join(const std::string& path, std::string_view key) {
  return path + "." + std::string(key);
}

// The keys allowed directly in `group` ("" = the table itself), sub-tables included.
std::vector<std::string_view> keys_in_group(std::span<const BoundParam> params,
                                            std::string_view group) {
  std::vector<std::string_view> keys;
  for (const BoundParam& p : params) {
    const std::string_view k = p.meta->key;
    std::string_view name;
    if (key_group(k) == group) {
      name = key_leaf(k);
    } else if (group.empty()) {
      name = k.substr(0, k.find('.'));
    }
    if (!name.empty() && std::find(keys.begin(), keys.end(), name) == keys.end()) {
      keys.push_back(name);
    }
  }
  return keys;
}

bool is_subtable(std::span<const BoundParam> params, std::string_view name) {
  return std::any_of(params.begin(), params.end(),
                     [&](const BoundParam& p) { return key_group(p.meta->key) == name; });
}

bool contains(const std::vector<std::string_view>& keys, std::string_view key) {
  return std::find(keys.begin(), keys.end(), key) != keys.end();
}

// Unknown keys in the table and in its inline tables; inline tables must be
// tables. `params` are all the table's keys, `active` those of the case's
// dimension (what a near miss is matched against).
void check_keys(const toml::table& table, std::span<const BoundParam> params,
                std::span<const BoundParam> active, const std::string& path, LoadContext& ctx) {
  const std::vector<std::string_view> top = keys_in_group(params, "");
  const std::vector<std::string_view> top_active = keys_in_group(active, "");
  for (const auto& [k, v] : table) {
    const std::string key = join(path, k.str());
    if (!contains(top, k.str())) {
      ctx.fail(ctx.where(k, v), key,
               "unknown key '" + key + "'" + unknown_key_hint(k.str(), top_active));
    }
    if (!is_subtable(params, k.str())) continue;
    const toml::table* sub = v.as_table();
    if (sub == nullptr) {
      ctx.fail(ctx.where(v), key, "expected an inline table { ... }, got " + type_name(v));
    }
    ctx.record(key, ctx.where(v));
    const std::vector<std::string_view> inner = keys_in_group(params, k.str());
    const std::vector<std::string_view> inner_active = keys_in_group(active, k.str());
    for (const auto& [k2, v2] : *sub) {
      if (!contains(inner, k2.str())) {
        const std::string key2 = join(key, k2.str());
        ctx.fail(ctx.where(k2, v2), key2,
                 "unknown key '" + key2 + "'" + suggestion(k2.str(), inner_active));
      }
    }
  }
}

// Keys given that belong only to the other dimension (no descriptor of this
// dimension has them): say which dimension and what to use instead.
void check_dimension(const toml::table* table, std::span<const BoundParam> params,
                     std::span<const BoundParam> active, const std::string& path,
                     const LoadContext& ctx, const CaseDimension& dim) {
  for (const BoundParam& p : params) {
    const ParamMeta& m = *p.meta;
    if (in_dimension(m, dim.value)) continue;
    const bool twin = std::any_of(active.begin(), active.end(),
                                  [&](const BoundParam& q) { return q.meta->key == m.key; });
    const Entry given = lookup(table, m.key);
    if (twin || given.value == nullptr) continue;
    std::string message = "'" + std::string(m.key) + "' is a " + (dim.value == 3 ? "2D" : "3D") +
                          " key, but " + dim.this_case();
    if (!m.dimension_hint.empty()) message += "; " + std::string(m.dimension_hint);
    ctx.fail(ctx.where(*given.key, *given.value), join(path, m.key), message);
  }
}

// A key given for another choice of its selector: say which choices it is for.
[[noreturn]] void fail_not_applicable(std::span<const BoundParam> params, const BoundParam& p,
                                      const Entry& given, const std::string& path,
                                      const LoadContext& ctx, int dimension) {
  const ParamMeta& m = *p.meta;
  const BoundParam& sel = *selector_of(params, key_group(m.key));
  const auto choice = static_cast<std::size_t>(std::get<EnumRef>(sel.ref).value());
  std::vector<std::string_view> for_choices;
  for (std::size_t i = 0; i < sel.meta->choices.size(); ++i) {
    const bool here = choice_in_dimension(*sel.meta, i, dimension);
    if (here && ((m.applies_to >> i) & 1u) != 0) for_choices.push_back(sel.meta->choices[i]);
  }
  ctx.fail(ctx.where(*given.key, *given.value), join(path, m.key),
           "'" + std::string(key_leaf(m.key)) + "' does not apply when " +
               join(path, sel.meta->key) + " = \"" + std::string(sel.meta->choices[choice]) +
               "\" (it is for " + quoted_list(for_choices) + ")");
}

// Keys given for another choice of the selector, and required keys missing.
void check_presence(const toml::table* table, std::span<const BoundParam> params,
                    const std::string& path, const std::string& label, LoadContext& ctx,
                    int dimension) {
  for (const BoundParam& p : params) {
    const ParamMeta& m = *p.meta;
    const std::string key = join(path, m.key);
    const Entry given = lookup(table, m.key);
    const bool applies = param_applies(params, p);
    if (given.value != nullptr && !applies) fail_not_applicable(params, p, given, path, ctx, dimension);
    if (given.value != nullptr || !m.required || !applies) continue;
    // Missing: name the inline table if that is what is missing.
    const std::string_view group = key_group(m.key);
    if (!group.empty() && find_entry(table, group).value == nullptr) {
      ctx.fail(ctx.find(path), join(path, group),
               "missing required key '" + std::string(group) + "' in " + label);
    }
    std::string what = std::string(m.description);
    if (!m.unit.empty()) what += ", " + std::string(m.unit);
    ctx.fail(ctx.find(key), key,
             "missing required key '" + std::string(key_leaf(m.key)) + "' in " +
                 (group.empty() ? label : join(path, group)) + " (" + describe_kind(m, dimension) + ": " +
                 what + ")");
  }
}

}  // namespace

void read_params(const toml::table* table, std::span<const BoundParam> params,
                 const std::string& path, const std::string& label, LoadContext& ctx,
                 const CaseDimension& dim) {
  std::vector<BoundParam> active;
  for (const BoundParam& p : params) {
    if (in_dimension(*p.meta, dim.value)) active.push_back(p);
  }
  if (table != nullptr) {
    ctx.record(path, ctx.where(*table));
    check_keys(*table, params, active, path, ctx);
  }
  check_dimension(table, params, active, path, ctx, dim);
  for (const BoundParam& p : active) {
    const Entry given = lookup(table, p.meta->key);
    if (given.value == nullptr) continue;  // keeps the default (optional: not set)
    const std::string key = join(path, p.meta->key);
    read_value(*given.value, *p.meta, p.ref, key, ctx, dim);
    ctx.record(key, ctx.where(*given.value));
  }
  check_presence(table, active, path, label, ctx, dim.value);
}

}  // namespace flotsam
