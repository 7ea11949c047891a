// Small scenes shared by the sim tests.
#pragma once

#include "scene/scene.hpp"

namespace flotsam::test {

// Still water 0.5 m deep in a 1.0 x 0.8 m tank at dx = 0.05 (square lattice:
// particle positions the tests can count).
inline Scene small_tank() {
  Scene s;
  s.fluid.spacing = 0.05;
  s.fluid.lattice = LatticeType::square;
  s.tank.size = {1.0, 0.8};
  s.tank.water_depth = 0.5;
  return s;
}

// Still water 0.4 m deep in a 2.0 x 0.8 m tank at dx = 0.04, a piston at x = 0.2
// making waves of height `height` (m) and period `period` (s) after a 0.3 s ramp.
inline Scene paddle_tank(double height = 0.03, double period = 1.0) {
  Scene s;
  s.case_settings.end_time = 10.0;
  s.fluid.spacing = 0.04;
  s.tank.size = {2.0, 0.8};
  s.tank.water_depth = 0.4;
  PaddleSpec p;
  p.x = 0.2;
  p.wave_height = height;
  p.period = period;
  p.ramp = 0.3;
  s.paddles.push_back(p);
  return s;
}

}  // namespace flotsam::test
