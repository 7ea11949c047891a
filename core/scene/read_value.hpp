// Reads one TOML value into a described field, checking its type and range.
// Internal to flotsam_scene.
#pragma once

#include <string>

#include <toml++/toml.h>

#include "scene/case_dimension.hpp"
#include "scene/load_context.hpp"
#include "scene/parameters.hpp"

namespace flotsam {

// "a string", "an integer", "a number", "an array", ... for messages.
std::string type_name(const toml::node& node);

// Throws CaseError (at the node, under `key`) if the value does not fit `meta`
// in a case of dimension `dim` (vectors' length, choices of that dimension).
void read_value(const toml::node& node, const ParamMeta& meta, const FieldRef& ref,
                const std::string& key, const LoadContext& ctx, const CaseDimension& dim);

}  // namespace flotsam
