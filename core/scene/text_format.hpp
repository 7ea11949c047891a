// Small text helpers shared by messages and save_case. Internal to flotsam_scene.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "scene/parameters.hpp"

namespace flotsam {

// Shortest text that reads back to the same double ("0.1", "1e-06", "-2.5").
std::string format_number(double v);

// The same, always a TOML float ("3" -> "3.0").
std::string format_toml_float(double v);

// Is s well-formed UTF-8 (what TOML text must be: no overlong forms, no
// surrogates, nothing above U+10FFFF)?
bool is_utf8(std::string_view s);

// A TOML basic string with quotes and escapes.
std::string quote_toml(std::string_view s);

// "\"a\", \"b\", \"c\"".
std::string quoted_list(std::span<const std::string_view> names);

// "> 0", ">= 0", "in [1, 3]", "in (0, 1]"; "" for an unbounded range.
std::string describe_range(const Range& r);

// What a parameter's value should look like: "a number", "an array of 2 numbers", ...
// (a spatial vector's length in a case of `dimension` 2 or 3; 0: either).
std::string describe_kind(const ParamMeta& p, int dimension = 0);

}  // namespace flotsam
