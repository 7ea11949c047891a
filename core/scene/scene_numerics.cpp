// Numerical defaults that follow the scene: classify it, put that kind's
// validated settings into [fluid] before the case's keys, record what stayed.
#include "scene/scene_numerics.hpp"

#include <algorithm>
#include <string_view>

#include "scene/text_format.hpp"

namespace flotsam {
namespace {

// A body moved back and forth by a prescribed law makes waves.
bool oscillates(const BodySpec& b) {
  return b.motion == MotionType::prescribed && b.prescribed.type != PrescribedType::constant;
}

// Calls visit(key, field, value, text) for each setting of the kind; `f` is
// FluidSettings (to set the fields) or const FluidSettings (to list them).
template <class Fluid, class Visit>
void for_each_default(Fluid& f, const Scene& scene, const std::string& kind, Visit&& visit) {
  if (kind == "waves") {
    // The flume's validated settings (docs/waves.md): h = 2 dx, water's viscosity, Adami walls
    visit("smoothing", f.smoothing, 2.0, format_toml_float(2.0));
    visit("viscosity.model", f.viscosity.model, ViscosityModel::laminar_sps, "\"laminar_sps\"");
    visit("viscosity.nu", f.viscosity.nu, 1.0e-6, format_toml_float(1.0e-6));
    // Walls from the water where waves run up and down an end wall or a paddle (dynamic walls that
    // the water leaves and covers ratchet their pressure up); a tank periodic along x has none
    if (!scene.tank.periodic[0]) visit("walls", f.walls, WallModel::adami_2012, "\"adami_2012\"");
  } else if (kind == "periodic_flow") {
    // Taylor-Green's validated settings (docs/validation.md): h = 2 dx, the viscous decay by
    // laminar viscosity (the case's nu is its Reynolds number), Molteni, Sun shifting
    visit("smoothing", f.smoothing, 2.0, format_toml_float(2.0));
    visit("viscosity.model", f.viscosity.model, ViscosityModel::laminar_sps, "\"laminar_sps\"");
    visit("density_diffusion.model", f.density_diffusion.model, DiffusionModel::molteni, "\"molteni\"");
    visit("shifting.model", f.shifting.model, ShiftingModel::sun_2017, "\"sun_2017\"");
  } else if (kind == "still_water") {
    // The hydrostatic, floating and wedge cases' settings (docs/validation.md)
    visit("smoothing", f.smoothing, 1.4, format_toml_float(1.4));
    visit("viscosity.alpha", f.viscosity.alpha, 0.03, format_toml_float(0.03));
    const bool free_body = std::any_of(scene.bodies.begin(), scene.bodies.end(),
                                       [](const BodySpec& b) { return b.motion == MotionType::free; });
    if (scene.dimension() == 3 && free_body) {
      // A floating body in 3D: the water's lattice aligned with the body's, walls from the water
      visit("lattice", f.lattice, LatticeType::square, "\"square\"");
      visit("walls", f.walls, WallModel::adami_2012, "\"adami_2012\"");
    }
  }
}

// Does the key matter with the models `f` ends up with?
bool applies(std::string_view key, const FluidSettings& f) {
  if (key == "viscosity.alpha") return f.viscosity.model == ViscosityModel::artificial;
  if (key == "viscosity.nu") return f.viscosity.model == ViscosityModel::laminar_sps;
  return true;
}

}  // namespace

NumericsChoice classify_numerics(const Scene& scene) {
  NumericsChoice c;
  // Waves: a paddle, a progressive wave, a body that oscillates
  if (!scene.paddles.empty()) {
    c.profile = "waves";
    c.reason = "a [[paddle]]";
    return c;
  }
  if (scene.initial_flow.type == InitialFlowType::progressive_wave) {
    c.profile = "waves";
    c.reason = "initial_flow progressive_wave";
    return c;
  }
  const auto moved = std::find_if(scene.bodies.begin(), scene.bodies.end(), oscillates);
  if (moved != scene.bodies.end()) {
    c.profile = "waves";
    c.reason = "body '" + moved->name + "' moved back and forth (prescribed " +
               (moved->prescribed.type == PrescribedType::table ? "table" : "sinusoid") + ")";
    return c;
  }
  // A flow without a free surface
  if (scene.initial_flow.type == InitialFlowType::taylor_green) {
    c.profile = "periodic_flow";
    c.reason = "initial_flow taylor_green";
    return c;
  }
  // Water at rest from the still-water depth only
  if (scene.water.empty() && scene.initial_flow.type == InitialFlowType::none && scene.tank.water_depth > 0) {
    c.profile = "still_water";
    c.reason = "water at rest to water_depth, no [[water]] block";
    return c;
  }
  c.profile = "free_surface_flow";
  c.reason = scene.water.empty() ? "no paddle, no still water" : "[[water]] block";
  return c;
}

void set_numerical_defaults(FluidSettings& fluid, const Scene& scene, const NumericsChoice& choice) {
  for_each_default(fluid, scene, choice.profile,
                   [](std::string_view, auto& field, auto value, const std::string&) { field = value; });
}

void record_numerical_defaults(NumericsChoice& choice, const FluidSettings& fluid, const Scene& scene,
                               const WrittenKey& written) {
  choice.applied.clear();
  for_each_default(fluid, scene, choice.profile,
                   [&](std::string_view key, auto&, auto, const std::string& text) {
                     if (!written(key) && applies(key, fluid)) choice.applied.emplace_back(std::string(key), text);
                   });
}

std::string numerics_line(const NumericsChoice& choice) {
  std::string line = "numerical defaults for " + choice.profile + " (" + choice.reason + "): ";
  if (choice.applied.empty()) return line + "none needed";
  for (std::size_t i = 0; i < choice.applied.size(); ++i) {
    if (i > 0) line += ", ";
    line += choice.applied[i].first + " = " + choice.applied[i].second;
  }
  return line;
}

}  // namespace flotsam
