// --view KEY=VALUE (repeatable) on `flotsam run` and `flotsam render`: a key
// of the case's [view] table (the 3D camera, the water's look, the slice;
// docs/rendering.md), e.g. --view projection=orthographic, --view
// "position=[0.15, -1, 0.2]", --view water=particles, --view slice.normal=y.
// Each one is the override "view.KEY=VALUE", applied as --set applies its
// own, so a bad key or value is the case loader's error naming it (exit 1).
// Plain options, no GL.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "key_value.hpp"

namespace flotsam::cli {

// Appends "view.KEY=VALUE" to `overrides` for each --view
inline void add_view_option(CLI::App& app, std::vector<std::string>& overrides) {
  app.add_option_function<std::vector<std::string>>(
         "--view",
         [&overrides](const std::vector<std::string>& values) {
           for (const std::string& v : values) overrides.push_back("view." + v);
         },
         "Set a key of the [view] table (3D camera, water, slice), e.g. fov_deg=20; as --set view.KEY=VALUE")
      ->type_name("KEY=VALUE")
      ->allow_extra_args(false)
      ->check(key_value_validator("KEY=VALUE of [view]"));
}

}  // namespace flotsam::cli
