// Parsed TOML -> Scene, table by table, through the descriptors.
// Internal to flotsam_scene.
#pragma once

#include <functional>

#include <toml++/toml.h>

#include "scene/load_context.hpp"
#include "scene/scene.hpp"

namespace flotsam {

// Reads every table (unknown tables are errors); no cross-field checks.
// [fluid] is read last: before it, `before_fluid` sees the scene read so far
// and may put defaults into scene.fluid that the case's [fluid] keys then
// override (the numerical defaults that follow the scene, scene_numerics.hpp).
Scene read_scene(const toml::table& root, LoadContext& ctx,
                 const std::function<void(Scene&)>& before_fluid = {});

}  // namespace flotsam
