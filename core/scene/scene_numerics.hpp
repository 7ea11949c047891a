// Numerical defaults that follow what the scene contains (issue 17 item 4).
//
// A case that writes no numerical [fluid] key gets the settings the
// validation suite passes with for that kind of scene (docs/validation.md
// "Defaults that follow the scene"). The loader classifies the scene from its
// other tables, puts the kind's settings into [fluid] first and reads the
// case's [fluid] keys (after --set) over them: a written key always wins. The
// kinds, first match:
//
//   waves:        a paddle, a progressive-wave initial flow, or a body moved
//                 back and forth (prescribed sinusoid or table): h = 2 dx,
//                 laminar + SPS viscosity with water's nu, walls extrapolated
//                 from the water (Adami et al. 2012) unless the tank is
//                 periodic along x — the flume's settings
//                 (cases/regular-waves.toml, docs/waves.md);
//   periodic_flow: a Taylor-Green initial flow (no free surface, no walls):
//                 h = 2 dx, laminar viscosity, Molteni density diffusion, Sun
//                 2017 shifting;
//   still_water:  the water starts at rest from tank.water_depth (no [[water]]
//                 block, no initial flow): h = 1.4 dx (the hexagonal lattice's
//                 SPH gradient of a linear field is then 0.2% short), artificial
//                 viscosity alpha = 0.03; in 3D with a free body also the square
//                 lattice (symmetric in x and y) and Adami walls;
//   free_surface_flow: everything else (dam breaks, water blocks): the struct
//                 defaults of FluidSettings (h = 1.3 dx, alpha = 0.01, Fourtakas
//                 density diffusion, dynamic walls).
#pragma once

#include <functional>
#include <string_view>

#include "scene/scene.hpp"

namespace flotsam {

// Which kind of scene `scene` is, and why (e.g. "a [[paddle]]"); its
// [fluid] table is not looked at. `applied` is left empty.
NumericsChoice classify_numerics(const Scene& scene);

// Puts the settings of `choice`'s kind into `fluid` (before the case's own
// [fluid] keys are read over them); `scene` is the classified scene.
void set_numerical_defaults(FluidSettings& fluid, const Scene& scene, const NumericsChoice& choice);

// Whether the case (after --set) writes a [fluid] key, dotted below [fluid]:
// "smoothing", "viscosity.model".
using WrittenKey = std::function<bool(std::string_view key)>;

// Records in choice.applied the kind's keys that the case left out and that
// apply to the models it ends up with (alpha with artificial viscosity, ...).
void record_numerical_defaults(NumericsChoice& choice, const FluidSettings& fluid, const Scene& scene,
                               const WrittenKey& written);

// The line a run prints: "numerical defaults for waves (a [[paddle]]):
// smoothing = 2.0, viscosity.model = "laminar_sps", ..." ("none needed" when
// the case writes them all).
std::string numerics_line(const NumericsChoice& choice);

}  // namespace flotsam
