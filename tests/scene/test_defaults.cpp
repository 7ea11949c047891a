// Defaults: what a minimal case gives, and the descriptor tables themselves.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <variant>

#include "scene/case_file.hpp"
#include "scene/parameters.hpp"
#include "scene_compare.hpp"
#include "test_cases.hpp"

namespace flotsam {
namespace {

// A minimal case differs from Scene{} only in what it sets, and in the
// numerical defaults of still water (scene_numerics.hpp: h 1.4 dx, alpha 0.03).
TEST(SceneDefaults, MinimalCaseKeepsStructDefaults) {
  const Scene s = load_case_string(test::minimal_case, "min.toml");
  Scene expected;
  expected.fluid.spacing = 0.05;
  expected.tank.size = {2.0, 1.0};
  expected.tank.water_depth = 0.5;
  expected.fluid.smoothing = 1.4;
  expected.fluid.viscosity.alpha = 0.03;
  EXPECT_EQ(s.numerics.profile, "still_water");
  EXPECT_TRUE(test::same_scene(s, expected));
  EXPECT_EQ(s.source_path, "min.toml");
  EXPECT_EQ(s.source_text, test::minimal_case);
  EXPECT_FALSE(s.beach.has_value());
  EXPECT_FALSE(s.reference.has_value());
  EXPECT_TRUE(s.bodies.empty());
}

// Spot checks of design.md's defaults, so a changed default is noticed: a
// dam break (a [[water]] block) keeps the table defaults (free_surface_flow).
TEST(SceneDefaults, DesignDefaults) {
  const Scene s = load_case_string(std::string(test::minimal_case) + "[[water]]\nmin = [0.0, 0.0]\nmax = [0.4, 0.8]\n",
                                   "min.toml");
  EXPECT_EQ(s.numerics.profile, "free_surface_flow");
  EXPECT_EQ(s.fluid.kernel, KernelType::wendland);
  EXPECT_DOUBLE_EQ(s.fluid.smoothing, 1.3);
  EXPECT_DOUBLE_EQ(s.fluid.density, 1000.0);
  EXPECT_EQ(s.fluid.viscosity.model, ViscosityModel::artificial);
  EXPECT_DOUBLE_EQ(s.fluid.viscosity.alpha, 0.01);
  EXPECT_EQ(s.fluid.density_diffusion.model, DiffusionModel::fourtakas);
  EXPECT_DOUBLE_EQ(s.fluid.density_diffusion.delta, 0.1);
  EXPECT_EQ(s.fluid.walls, WallModel::dynamic);
  EXPECT_EQ(s.fluid.integrator, IntegratorType::symplectic);
  EXPECT_EQ(s.fluid.verlet_euler_interval, 40);
  EXPECT_DOUBLE_EQ(s.fluid.cfl, 0.2);
  EXPECT_DOUBLE_EQ(s.fluid.sound_speed, 0.0);
}

// Defaults of a body, taken from BodySpec{} where the case says nothing.
TEST(SceneDefaults, BodyDefaults) {
  const Scene s = load_case_string(test::with_minimal(R"([[body]]
name = "c"
shape = { type = "cylinder", diameter = 0.2 }
position = [1.0, 0.5]
density = 500.0
)"),
                                   "b.toml");
  ASSERT_EQ(s.bodies.size(), 1u);
  const BodySpec& b = s.bodies[0];
  EXPECT_EQ(b.motion, MotionType::free);
  EXPECT_EQ(b.dofs, (std::array<bool, 3>{true, true, true}));
  EXPECT_FALSE(b.mass.has_value());
  EXPECT_FALSE(b.centre_of_mass.has_value());
  EXPECT_FALSE(b.moment_of_inertia.has_value());
  EXPECT_DOUBLE_EQ(b.angle_deg, 0.0);
}

// Checks one bound default value against its descriptor.
void check_default(const std::string& key, const BoundParam& b) {
  const ParamMeta& m = *b.meta;
  SCOPED_TRACE(key);
  EXPECT_FALSE(m.description.empty());
  if (m.kind == ParamKind::enumeration || m.kind == ParamKind::flags) {
    EXPECT_FALSE(m.choices.empty());
  }
  std::visit(
      [&](auto field) {
        using F = decltype(field);
        if constexpr (std::is_same_v<F, double*>) {
          EXPECT_TRUE(m.range.contains(*field)) << *field;
        } else if constexpr (std::is_same_v<F, int*>) {
          EXPECT_TRUE(m.range.contains(*field)) << *field;
        } else if constexpr (std::is_same_v<F, Vec2d*>) {
          EXPECT_TRUE(m.range.contains((*field)[0]) && m.range.contains((*field)[1]));
        } else if constexpr (std::is_same_v<F, Vec3d*>) {
          // A default-constructed struct holds the 2D defaults: z = 0, never written
          EXPECT_TRUE(m.range.contains((*field)[0]) && m.range.contains((*field)[1]));
          EXPECT_EQ((*field)[2], 0.0) << "z of " << key;
        } else if constexpr (std::is_same_v<F, EnumRef>) {
          EXPECT_GE(field.value(), 0);
          EXPECT_LT(field.value(), static_cast<int>(m.choices.size()));
        } else if constexpr (std::is_same_v<F, std::span<bool>>) {
          EXPECT_EQ(field.size(), m.choices.size());
        } else if constexpr (std::is_same_v<F, std::optional<double>*> ||
                             std::is_same_v<F, std::optional<Vec2d>*> ||
                             std::is_same_v<F, std::optional<Vec3d>*>) {
          EXPECT_TRUE(m.optional);
          EXPECT_FALSE(field->has_value());
        }
      },
      b.ref);
}

// Every default lies in its own range, keys are unique, selectors are enums,
// and keys limited to some choices sit in a group that has a selector.
TEST(SceneParameters, DescriptorsAgreeWithStructDefaults) {
  Scene scratch;
  std::size_t tables = 0;
  for_each_table(scratch, [&](const TableInfo& info, auto&, auto params) {
    ++tables;
    using P = std::remove_cv_t<typename decltype(params)::element_type>;
    typename P::object_type object{};
    const std::vector<BoundParam> bound = bind(object, params);
    // Keys are unique within each dimension (body.dofs has a 2D and a 3D descriptor)
    for (const int dimension : {2, 3}) {
      std::set<std::string_view> keys;
      for (const BoundParam& b : bind(object, params, dimension)) {
        EXPECT_TRUE(keys.insert(b.meta->key).second) << "duplicate " << info.name << "." << b.meta->key;
      }
    }
    for (const BoundParam& b : bound) {
      const std::string key = std::string(info.name) + "." + std::string(b.meta->key);
      EXPECT_NE(b.meta->dimensions & in_both, 0u) << key << " belongs to no dimension";
      check_default(key, b);
      if (b.meta->selector) {
        EXPECT_EQ(b.meta->kind, ParamKind::enumeration) << key;
      }
      if (b.meta->applies_to != ~0u) {
        EXPECT_NE(selector_of(bound, key_group(b.meta->key)), nullptr) << key;
      }
    }
  });
  EXPECT_EQ(tables, 16u);
}

// The kinds the studio will pick widgets by.
TEST(SceneParameters, KindsFollowFieldTypes) {
  const auto fluid = fluid_parameters();
  auto find = [&](std::string_view key) -> const ParamMeta& {
    for (const auto& p : fluid) {
      if (p.key == key) return p;
    }
    throw std::runtime_error("no key " + std::string(key));
  };
  EXPECT_EQ(find("spacing").kind, ParamKind::number);
  EXPECT_EQ(find("spacing").unit, "m");
  EXPECT_TRUE(find("spacing").required);
  EXPECT_EQ(find("gravity").kind, ParamKind::vec2);
  EXPECT_EQ(find("kernel").kind, ParamKind::enumeration);
  EXPECT_EQ(find("verlet_euler_interval").kind, ParamKind::integer);
  EXPECT_EQ(find("viscosity.model").kind, ParamKind::enumeration);
  EXPECT_TRUE(find("viscosity.model").selector);
  const auto body = case_schema()[5];
  EXPECT_EQ(body.info.name, "body");
  EXPECT_EQ(body.form, TableForm::array);
  EXPECT_TRUE(body.has_name_key());
  ASSERT_NE(body.find("mass"), nullptr);
  EXPECT_TRUE(body.find("mass")->optional);
  EXPECT_EQ(body.find("dofs")->kind, ParamKind::flags);
  EXPECT_EQ(body.find("shape.points")->kind, ParamKind::vec2_list);
  EXPECT_EQ(subtable_names(body), (std::vector<std::string_view>{"shape", "prescribed"}));
  EXPECT_EQ(case_schema()[9].form, TableForm::optional);  // beach
}

// A bound descriptor reads and writes the real field.
TEST(SceneParameters, BoundParamsReferToTheObject) {
  FluidSettings fluid;
  const std::vector<BoundParam> bound = bind(fluid, fluid_parameters());
  for (const BoundParam& b : bound) {
    if (b.meta->key == "spacing") *std::get<double*>(b.ref) = 0.125;
    if (b.meta->key == "kernel") std::get<EnumRef>(b.ref).assign(1);
    if (b.meta->key == "viscosity.alpha") *std::get<double*>(b.ref) = 0.5;
  }
  EXPECT_EQ(fluid.spacing, 0.125);
  EXPECT_EQ(fluid.kernel, KernelType::cubic);
  EXPECT_EQ(fluid.viscosity.alpha, 0.5);
}

}  // namespace
}  // namespace flotsam
