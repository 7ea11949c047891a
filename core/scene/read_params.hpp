// Reads one case-file table into bound fields. Internal to flotsam_scene.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include <toml++/toml.h>

#include "scene/case_dimension.hpp"
#include "scene/load_context.hpp"
#include "scene/parameters.hpp"

namespace flotsam {

// Checks for unknown keys (also inside inline tables such as shape), reads
// every given key, then checks required keys and keys that do not apply to
// the table's selector (e.g. shape.type). Keys of the other dimension than
// `dim` are errors that say which dimension they belong to. `table` may be
// null (not given); `path` is the dotted path ("fluid", "body.wedge",
// "water[1]"), `label` how the table is written ("[fluid]", "[[body]]").
void read_params(const toml::table* table, std::span<const BoundParam> params,
                 const std::string& path, const std::string& label, LoadContext& ctx,
                 const CaseDimension& dim);

// Suffix for an unknown key `leaf` among `candidates`: "; did you mean 'x'?",
// "; 'leaf' belongs in [tank]" or "; expected one of: ...". With
// elsewhere_first, another table that has the key wins over a near miss.
std::string unknown_key_hint(std::string_view leaf, std::span<const std::string_view> candidates,
                             bool elsewhere_first = false);

}  // namespace flotsam
