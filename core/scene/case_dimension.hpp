// The dimension of a case being loaded, and why: found before any table is
// read, from [case] dimension or else the length of [tank] size. Internal to
// flotsam_scene.
#pragma once

#include <string>

#include <toml++/toml.h>

#include "scene/load_context.hpp"

namespace flotsam {

struct CaseDimension {
  int value = 2;       // 2 or 3
  std::string reason;  // "tank.size has 3", "case.dimension = 3"; "" when neither says (2D)

  // "2D" or "3D".
  std::string name() const { return std::to_string(value) + "D"; }
  // "this case is 3D (tank.size has 3)", for messages.
  std::string this_case() const;
};

// Reads case.dimension (when it is 2 or 3; otherwise the [case] reader
// reports it) and the length of tank.size (when 2 or 3). Throws CaseError at
// tank.size, naming both, when they disagree.
CaseDimension find_dimension(const toml::table& root, const LoadContext& ctx);

}  // namespace flotsam
