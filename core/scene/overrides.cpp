// --set: resolve the dotted path against the schema and the parsed case, then
// put the parsed VALUE there, remembering it came from the command line.
#include "scene/overrides.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <system_error>
#include <optional>

#include "scene/case_file.hpp"
#include "scene/nearest_key.hpp"
#include "scene/parameters.hpp"
#include "scene/text_format.hpp"

namespace flotsam {
namespace {

std::string trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return std::string(s.substr(first, last - first + 1));
}

bool is_index(std::string_view s) {
  return !s.empty() && std::all_of(s.begin(), s.end(),
                                   [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

// "body[1].shape.diameter" -> {"body", "1", "shape", "diameter"}; empty on a bad path.
std::vector<std::string> split_path(std::string_view key) {
  std::string flat;
  for (const char c : key) {
    if (c == '[') {
      flat += '.';
    } else if (c != ']') {
      flat += c;
    }
  }
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= flat.size()) {
    const auto dot = std::min(flat.find('.', start), flat.size());
    out.push_back(flat.substr(start, dot - start));
    if (out.back().empty()) return {};
    start = dot + 1;
  }
  return out;
}

// One --set argument being applied.
struct Override {
  std::string label;  // "--set KEY=VALUE"
  std::string key;
  std::string value_text;

  [[noreturn]] void fail(const std::string& message) const {
    throw CaseError(label, 0, 0, key, message);
  }

  // The [[name]] element selected by index or by name.
  toml::table& element(toml::table& root, const TableSchema& table, const std::string& selector) const {
    const std::string name(table.info.name);
    toml::array* array = root.get(name) != nullptr ? root.get(name)->as_array() : nullptr;
    const std::size_t count = array != nullptr ? array->size() : 0;
    if (is_index(selector)) {
      // Digits only; too many for a size_t is as much "no such element" as 7 of 3
      std::size_t i = 0;
      const auto [end, error] = std::from_chars(selector.data(), selector.data() + selector.size(), i);
      if (error != std::errc() || end != selector.data() + selector.size() || i >= count) {
        fail("there is no [[" + name + "]] number " + selector + " (the case has " +
             std::to_string(count) + ", counting from 0)");
      }
      toml::table* t = array->get(i)->as_table();
      if (t == nullptr) fail("'" + name + "' in the case file is not an array of tables");
      return *t;
    }
    if (!table.has_name_key()) {
      fail("[[" + name + "]] tables are picked by index, e.g. " + name + ".0.KEY");
    }
    std::vector<std::string_view> names;
    for (std::size_t i = 0; i < count; ++i) {
      toml::table* t = array->get(i)->as_table();
      const toml::node* n = t != nullptr ? t->get("name") : nullptr;
      if (n == nullptr || !n->is_string()) continue;
      if (n->as_string()->get() == selector) return *t;
      names.push_back(n->as_string()->get());
    }
    if (names.empty()) fail("the case has no named [[" + name + "]] to set");
    fail("no [[" + name + "]] named '" + selector + "'" + suggestion(selector, names));
  }

  // The table to set the key in: created if missing (single tables and inline tables).
  toml::table& child_table(toml::table& parent, const std::string& name, const std::string& shown) const {
    toml::node* n = parent.get(name);
    if (n == nullptr) {
      n = &parent.insert_or_assign(name, toml::table{}).first->second;
    }
    if (!n->is_table()) fail("cannot set it: '" + shown + "' in the case file is not a table");
    return *n->as_table();
  }

  // The value as TOML if it parses (1, [0, 1], true, "x", { ... }), else as text.
  toml::table parse_value(const ParamMeta* target) const {
    std::optional<toml::table> parsed;
    try {
      parsed = toml::parse("v = " + value_text);
    } catch (const toml::parse_error&) {
    }
    const bool wants_text = target != nullptr && (target->kind == ParamKind::string ||
                                                  target->kind == ParamKind::enumeration);
    if (!parsed || parsed->size() != 1 || parsed->get("v") == nullptr ||
        (wants_text && !parsed->get("v")->is_string())) {
      toml::table t;
      t.insert("v", value_text);
      return t;
    }
    return std::move(*parsed);
  }

  void apply(toml::table& root, LoadContext& ctx) const {
    const std::vector<std::string> seg = split_path(key);
    if (seg.empty()) fail("malformed key; expected a dotted path such as fluid.spacing");
    const std::vector<TableSchema> schema = case_schema();
    const auto table = std::find_if(schema.begin(), schema.end(),
                                    [&](const TableSchema& t) { return t.info.name == seg[0]; });
    if (table == schema.end()) {
      std::vector<std::string_view> names;
      for (const TableSchema& t : schema) names.push_back(t.info.name);
      fail("unknown table '" + seg[0] + "'" + suggestion(seg[0], names));
    }
    // The table holding the keys, and the key path inside it.
    const bool array = table->form == TableForm::array;
    if (array && seg.size() < 2) fail("pick a [[" + seg[0] + "]] by name or index, e.g. " + seg[0] + ".0.KEY");
    const std::size_t first_key = array ? 2 : 1;
    if (seg.size() <= first_key) fail("expected a key after '" + key + "'");
    std::string inner;
    for (std::size_t i = first_key; i < seg.size(); ++i) inner += (inner.empty() ? "" : ".") + seg[i];
    const ParamMeta* target = table->find(inner);
    const std::vector<std::string_view> groups = subtable_names(*table);
    const bool is_group = seg.size() == first_key + 1 &&
                          std::find(groups.begin(), groups.end(), inner) != groups.end();
    if (target == nullptr && !is_group) {
      std::vector<std::string_view> keys(groups.begin(), groups.end());
      for (const ParamMeta* p : table->params) {
        // A key of both dimensions has two descriptors (body.dofs): list it once
        if (std::find(keys.begin(), keys.end(), p->key) == keys.end()) keys.push_back(p->key);
      }
      fail("unknown key '" + key + "'" + suggestion(inner, keys));
    }
    toml::table* where = array ? &element(root, *table, seg[1]) : &child_table(root, seg[0], seg[0]);
    if (seg.size() == first_key + 2) where = &child_table(*where, seg[first_key], inner);
    // Move the parsed value node into place and mark it as coming from --set.
    toml::table parsed = parse_value(target);
    const std::string& leaf = seg.back();
    parsed.get("v")->visit([&](auto& node) { where->insert_or_assign(leaf, std::move(node)); });
    ctx.mark_override(*where->get(leaf), label);
  }
};

}  // namespace

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides,
                     LoadContext& ctx) {
  for (const std::string& argument : overrides) {
    const std::string label = "--set " + argument;
    const auto eq = argument.find('=');
    const std::string key = trim(std::string_view(argument).substr(0, eq));
    if (eq == std::string::npos || key.empty()) {
      throw CaseError(label, 0, 0, "", "expected KEY=VALUE, e.g. fluid.spacing=0.01");
    }
    // TOML text is UTF-8; a value taken as plain text must be too (else it
    // goes into the scene and save_case writes a file that does not load)
    if (!is_utf8(argument)) throw CaseError(label, 0, 0, key, "not valid UTF-8 text");
    const Override o{label, key, trim(std::string_view(argument).substr(eq + 1))};
    o.apply(root, ctx);
  }
}

}  // namespace flotsam
