// Hinges end to end (issue 20; docs/bodies.md "Hinges", docs/wave-energy.md):
// - cases/flap-wec.toml briefly, its flap kicked into a turn: it ends "ok",
//   the flap turns about its hinge (its centre of mass stays 0.5 m from it),
//   bodies.csv gains hinge_fx,hinge_fy after pto_force,pto_power, and
//   summary.json's bodies.flap has mean_power > 0 and energy equal to the
//   integral of pto_power (trapezoids of the rows, within 1%);
// - a pendulum in air (a puddle of water far from it) released at 0.2 rad:
//   the reaction at release is the closed form, and it swings with the
//   compound pendulum's period (within 0.1%; the rows are 5 ms apart);
// - a run with a hinge stopped and continued (--restart) gives the same
//   bodies.csv bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "cli_support.hpp"

namespace fs = std::filesystem;

namespace {

using cli_test::slurp;
using Rows = std::vector<std::vector<std::string>>;

cli_test::CliResult run_flotsam(const std::string& args, const fs::path& cwd) {
  return cli_test::run_in(FLOTSAM_EXE, args, cwd);
}

// bodies.csv's header and the rows of one body.
struct BodyRows {
  std::vector<std::string> header;
  Rows rows;
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return std::stod(rows.at(row).at(column(name))); }
};
BodyRows rows_of(const fs::path& csv, const std::string& body, Rows* others = nullptr) {
  const Rows all = cli_test::read_csv_rows(csv);
  BodyRows r;
  r.header = all.at(0);
  for (std::size_t i = 1; i < all.size(); ++i) {
    if (all[i].at(1) == body) r.rows.push_back(all[i]);
    else if (others) others->push_back(all[i]);
  }
  return r;
}

TEST(CliHinge, FlapWecTurnsAndAbsorbsWhatItsPowerIntegratesTo) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_hinge_flap");
  const fs::path flap = fs::path(FLOTSAM_SOURCE_DIR) / "cases" / "flap-wec.toml";
  // 0.3 s, the flap kicked shorewards (clockwise) at 0.5 rad/s; output every 0.01 s; the window [0.15, 0.3];
  // the hinge's point set again as the case has it (--set reaches [[hinge]] by index)
  const auto r = run_flotsam("run " + cli_test::quoted(flap) +
                                 " -o out --set case.end_time=0.3 --set case.output_interval=0.01"
                                 " --set body.flap.angular_velocity=-0.5 --set pto.0.window=[0.15,0.3]"
                                 " --set hinge.0.point=[3.2,0.15]"
                                 " --threads 1 --quiet --no-png",
                             dir);
  ASSERT_EQ(r.code, 0) << r.err;
  Rows paddle;
  const BodyRows b = rows_of(dir / "out" / "bodies.csv", "flap", &paddle);
  ASSERT_EQ(b.header.size(), 17u);
  EXPECT_EQ(b.header.at(13), "pto_force");
  EXPECT_EQ(b.header.at(14), "pto_power");
  EXPECT_EQ(b.header.at(15), "hinge_fx");
  EXPECT_EQ(b.header.at(16), "hinge_fy");
  for (const auto& row : paddle) {  // the paddle has no hinge
    EXPECT_EQ(row.at(15), "0");
    EXPECT_EQ(row.at(16), "0");
  }
  ASSERT_EQ(b.rows.size(), 31u);
  double turned = 0.0, integral = 0.0;
  for (std::size_t i = 0; i < b.rows.size(); ++i) {
    // On the hinge: |G - P| = 0.5 m; V = omega z x (G - P); M = -c omega
    const double rx = b.at(i, "x") - 3.2, ry = b.at(i, "y") - 0.15, w = b.at(i, "omega");
    EXPECT_NEAR(std::hypot(rx, ry), 0.5, 1e-6);
    EXPECT_NEAR(b.at(i, "vx"), -w * ry, 1e-6);
    EXPECT_NEAR(b.at(i, "vy"), w * rx, 1e-6);
    EXPECT_NEAR(b.at(i, "pto_force"), -200.0 * w, 1e-6 * (1 + 200 * std::abs(w)));
    turned = std::max(turned, std::abs(b.at(i, "angle")));
    if (i > 0 && b.at(i - 1, "time") >= 0.15 - 1e-9)
      integral += 0.5 * (b.at(i, "time") - b.at(i - 1, "time")) * (b.at(i - 1, "pto_power") + b.at(i, "pto_power"));
  }
  // At t = 0 (no loads yet: the weight alone) R = (0, m g - m omega0^2 d) = (0, 976.5) N/m;
  // later the pin holds the flap down against its net buoyancy (1668 - 981 = 687 N/m at rest)
  EXPECT_NEAR(b.at(0, "hinge_fx"), 0.0, 1e-9);
  EXPECT_NEAR(b.at(0, "hinge_fy"), 100.0 * 9.81 - 100.0 * 0.25 * 0.5, 1e-6);
  double held = 0.0;
  for (std::size_t i = 1; i < b.rows.size(); ++i) held += b.at(i, "hinge_fy") / static_cast<double>(b.rows.size() - 1);
  EXPECT_LT(held, 0.0);
  const auto summary = nlohmann::json::parse(slurp(dir / "out" / "summary.json"));
  EXPECT_EQ(summary["status"], "ok");
  const auto& f = summary["bodies"]["flap"];
  const double mean_power = f["mean_power"].get<double>(), energy = f["energy"].get<double>();
  std::printf("flap 0.3 s: turned up to %.4f rad; mean_power %.5g W/m, energy %.5g J/m, trapezoids %.5g J/m "
              "(%+.3f%%); hinge_fy at t = 0 %.2f N/m, mean after %.1f N/m\n",
              turned, mean_power, energy, integral, 100 * (energy / integral - 1), b.at(0, "hinge_fy"), held);
  EXPECT_GT(turned, 0.01);
  EXPECT_GT(mean_power, 0.0);
  EXPECT_NEAR(energy, integral, 0.01 * integral);
  EXPECT_NEAR(energy, mean_power * 0.15, 1e-9 * energy);
}

// A 0.1 m x 0.3 m box of 600 kg/m^3 (18 kg/m) hung from a hinge 0.2 m above
// its centre, in air, released from rest turned 0.2 rad about the hinge;
// the water a puddle in the far corner.
constexpr const char* pendulum_case = R"(
[case]
name = "pendulum"
end_time = 2.0
output_interval = 0.005

[fluid]
spacing = 0.02

[tank]
size = [2.0, 1.2]

[[water]]
min = [1.6, 0.0]
max = [2.0, 0.1]

[[body]]
name = "bob"
shape = { type = "box", size = [0.1, 0.3] }
position = [0.6397338661590122, 0.6039866844317517]   # P + 0.2 m (sin 0.2, -cos 0.2)
angle_deg = 11.459155902616466   # 0.2 rad: the body turned with it
density = 600.0
motion = "free"

[[hinge]]
body = "bob"
point = [0.6, 0.8]
)";

TEST(CliHinge, PendulumInAirSwingsAsTheClosedForm) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_hinge_pendulum");
  std::ofstream(dir / "case.toml") << pendulum_case;
  const auto r = run_flotsam("run case.toml -o out --threads 1 --quiet --no-png", dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const BodyRows b = rows_of(dir / "out" / "bodies.csv", "bob");
  ASSERT_GT(b.rows.size(), 300u);
  // The box's mass and inertia (compile_bodies: the shape's closed forms),
  // m = 18 kg/m, I_G = m (0.1^2 + 0.3^2) / 12, I_P = I_G + m d^2
  constexpr double g = 9.81, m = 18.0, d = 0.2, theta0 = 0.2;
  const double inertia = m * (0.01 + 0.09) / 12 + m * d * d;
  // At release: omega = 0, alpha = -m g d sin(theta0) / I_P, R = m alpha z x r + (0, m g)
  const double alpha = -m * g * d * std::sin(theta0) / inertia;
  const double rx = d * std::sin(theta0), ry = -d * std::cos(theta0);
  EXPECT_NEAR(b.at(0, "hinge_fx"), -m * alpha * ry, 1e-6 * m * g);
  EXPECT_NEAR(b.at(0, "hinge_fy"), m * alpha * rx + m * g, 1e-6 * m * g);
  // Upward zero crossings of the angle
  std::vector<double> up;
  for (std::size_t i = 1; i < b.rows.size(); ++i) {
    const double a0 = b.at(i - 1, "angle"), a1 = b.at(i, "angle"), t0 = b.at(i - 1, "time"), t1 = b.at(i, "time");
    if (a0 < 0 && a1 >= 0) up.push_back(t0 + (t1 - t0) * (-a0) / (a1 - a0));
  }
  ASSERT_GE(up.size(), 2u);
  const double period = (up.back() - up.front()) / static_cast<double>(up.size() - 1);
  const double closed = 2 * std::numbers::pi * std::sqrt(inertia / (m * g * d)) * (1 + theta0 * theta0 / 16);
  std::printf("pendulum in air: period %.5f s, closed form %.5f s (%+.3f%%); hinge at release (%.4f, %.4f) N/m\n",
              period, closed, 100 * (period / closed - 1), b.at(0, "hinge_fx"), b.at(0, "hinge_fy"));
  EXPECT_NEAR(period, closed, 0.001 * closed);
}

TEST(CliHinge, RestartContinuesTheHingeBitForBit) {
  const fs::path dir = cli_test::fresh_test_dir("flotsam_cli_hinge_restart");
  std::ofstream(dir / "case.toml") << R"(
[case]
name = "tiny-flap"
end_time = 0.2
output_interval = 0.02

[fluid]
spacing = 0.02

[tank]
size = [1.2, 0.6]
water_depth = 0.3

[[body]]
name = "flap"
shape = { type = "box", size = [0.06, 0.3] }
position = [0.6, 0.25]
density = 500.0
angular_velocity = 0.5

[[hinge]]
body = "flap"
point = [0.6, 0.1]

[[pto]]
body = "flap"
dof = "rotation"
damping = 5.0
window = [0.05, 0.15]
)";
  cli_test::run_whole_and_restarted(FLOTSAM_EXE, dir, "0.1", "0.2", " --threads 2 --quiet --no-png");
  if (HasFatalFailure()) return;
  const std::string whole = slurp(dir / "whole" / "bodies.csv");
  EXPECT_EQ(whole, slurp(dir / "part" / "bodies.csv"));
  EXPECT_NE(whole.find(",hinge_fx,hinge_fy\n"), std::string::npos);
  const auto a = nlohmann::json::parse(slurp(dir / "whole" / "summary.json"))["bodies"]["flap"];
  const auto b = nlohmann::json::parse(slurp(dir / "part" / "summary.json"))["bodies"]["flap"];
  EXPECT_EQ(a["angle"], b["angle"]);
  EXPECT_EQ(a["energy"], b["energy"]);
  EXPECT_NE(a["angle"].get<double>(), 0.0);
}

}  // namespace
