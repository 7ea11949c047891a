// Case texts and helpers shared by the scene tests.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

#include "scene/case_file.hpp"

namespace flotsam::test {

// The smallest valid case: spacing, tank size and some water.
inline constexpr std::string_view minimal_case = R"([fluid]
spacing = 0.05

[tank]
size = [2.0, 1.0]
water_depth = 0.5
)";

// Every key, each with a value other than its default.
inline constexpr std::string_view every_key_case = R"([case]
name = "every-key"
end_time = 2.5
output_interval = 0.05

[fluid]
spacing = 0.01
density = 1025.0
gravity = [0.5, -9.0]
kernel = "cubic"
smoothing = 1.5
sound_speed = 40
viscosity = { model = "laminar_sps", nu = 2.0e-6 }
density_diffusion = { model = "molteni", delta = 0.2 }
walls = "adami_2012"
integrator = "verlet"
verlet_euler_interval = 25
cfl = 0.3

[tank]
size = [4.0, 2.0]
water_depth = 1.0
periodic = ["x"]

[[water]]
min = [0.0, 1.0]
max = [0.5, 1.5]
velocity = [0.1, -0.2]

[initial_flow]
type = "taylor_green"
speed = 0.5

[[body]]
name = "wedge"
shape = { type = "wedge", deadrise_deg = 25, breadth = 0.4, height = 0.25 }
position = [2.0, 1.2]
angle_deg = 5.0
mass = 120.0
motion = "prescribed"
velocity = [0.0, -6.15]
angular_velocity = 0.1
dofs = ["y"]
centre_of_mass = [0.0, 0.1]
moment_of_inertia = 3.5

[[body]]
name = "box"
shape = { type = "box", size = [0.3, 0.2] }
position = [1.0, 1.0]
density = 500

[[body]]
name = "cyl"
shape = { type = "cylinder", diameter = 0.3 }
position = [3.0, 1.0]
density = 250.0
motion = "fixed"

[[body]]
name = "poly"
shape = { type = "polygon", points = [[0.0, 0.0], [0.2, 0.0], [0.1, 0.15]] }
position = [3.5, 1.5]
density = 300.0
dofs = []

[[mooring]]
body = "cyl"
anchor = [3.0, 0.0]
attachment = [0.0, -0.15]
slack = 0.05
stiffness = 1.5e4
damping = 10.0

[[paddle]]
type = "flap"
x = 0.3
wave_height = 0.15
period = 1.5
ramp = 1.0
hinge_y = 0.2
second_order = true

[[damping_zone]]
x = [3.0, 4.0]
strength = 2.0

[beach]
toe_x = 2.5
slope = 0.2

[[gauge]]
name = "g1"
x = 1.5

[[probe]]
name = "p1"
position = [1.0, 0.5]

[[probe]]
name = "s1"
position = [3.0, 0.0]
on = "wall"
diameter = 0.004

[reference]
kind = "hydrostatic_pressure"

[[pto]]
body = "box"
dof = "rotation"
damping = 12.5
stiffness = 40.0
friction = 1.5
friction_velocity = 0.002
window = [0.5, 1.5]
)";

// The example of design.md's "Case files" section, verbatim.
inline constexpr std::string_view design_example = R"([case]
name = "buoyant-cylinder"
end_time = 3.0            # s
output_interval = 0.02    # s between recorded frames and CSV rows

[fluid]
spacing = 0.02            # particle spacing dx, m
density = 1000.0          # kg/m^3
gravity = [0.0, -9.81]
kernel = "wendland"       # "wendland" | "cubic"              (optional, defaults shown)
smoothing = 1.3           # h / spacing
sound_speed = 0.0         # m/s; 0 = automatic
viscosity = { model = "artificial", alpha = 0.01 }   # or { model = "laminar_sps", nu = 1.0e-6 }
density_diffusion = { model = "fourtakas", delta = 0.1 }   # model: "fourtakas" | "molteni" | "none"
integrator = "symplectic" # "symplectic" | "verlet"
cfl = 0.2

[tank]
size = [3.0, 2.5]         # walls at x = 0, x = size[0], y = 0; open top
water_depth = 1.5         # still water fills the tank to this height (0: none)

[[water]]                 # optional blocks of water, e.g. a dam-break column
min = [0.0, 0.0]
max = [1.0, 2.0]

[[body]]
name = "cylinder"
shape = { type = "cylinder", diameter = 0.5 }
# other shapes: { type = "wedge", deadrise_deg = 30, breadth = 0.5, height = 0.2 }
#               { type = "box", size = [0.5, 0.3] }   { type = "polygon", points = [...] }
position = [1.5, 1.25]    # centre (cylinder, box); keel apex (wedge)
density = 250.0           # or: mass = 49.1 (kg per metre of width)
motion = "free"           # "free" | "prescribed" | "fixed"
velocity = [0.0, 0.0]     # initial velocity (free) or constant velocity (prescribed)
dofs = ["x", "y", "rotation"]   # free degrees of freedom

[[mooring]]
body = "cylinder"
anchor = [1.5, 0.0]       # on the ground, world frame
attachment = [0.0, -0.25] # on the body, body frame
slack = 0.1               # extension before the spring bites, m
stiffness = 2.0e4         # N/m per metre of width

[[paddle]]
type = "piston"           # or "flap"
x = 0.2
wave_height = 0.2
period = 2.0
ramp = 2.0

[[damping_zone]]         # relaxes velocities to zero, growing from x[0] to x[1]
x = [4.0, 6.0]

[beach]                  # a fixed sloping bottom from toe_x to the end of the tank
toe_x = 4.0
slope = 0.1              # rise over run

[[gauge]]
name = "g1"
x = 2.5
[[probe]]
name = "p1"
position = [1.5, 0.5]
)";

// Loads `text` (named "case.toml") and returns the CaseError it must throw.
inline CaseError load_error(std::string_view text, const std::vector<std::string>& overrides = {}) {
  try {
    load_case_string(text, "case.toml", overrides);
  } catch (const CaseError& e) {
    return e;
  }
  ADD_FAILURE() << "expected a CaseError for:\n" << text;
  return CaseError("", 0, 0, "", "no error");
}

// The minimal case plus `extra` TOML text appended.
inline std::string with_minimal(std::string_view extra) {
  return std::string(minimal_case) + "\n" + std::string(extra);
}

}  // namespace flotsam::test
