#include "sim/steer.hpp"

#include <cmath>
#include <stdexcept>

#include "sim/compile_bodies.hpp"
#include "waves/paddle_drive.hpp"

namespace flotsam {

std::vector<std::string> steer_paddle(const Model& m, State& s, std::size_t paddle, double wave_height, double period) {
  const BodyModel* body = nullptr;
  for (const BodyModel& b : m.bodies)
    if (b.paddle && b.paddle->drive == paddle) body = &b;
  if (body == nullptr || paddle >= s.paddles.size())
    throw std::invalid_argument("there is no paddle " + std::to_string(paddle + 1) + " to steer");
  if (!(wave_height > 0.0) || !(period > 0.0))
    throw std::invalid_argument("paddle " + std::to_string(paddle + 1) + ": wave_height and period must be positive");
  const PaddleMotion& p = *body->paddle;
  if (!p.components.empty())
    throw std::invalid_argument("paddle " + std::to_string(paddle + 1) +
                                " makes an irregular sea (waves = {...}): its waves are not steered");
  const double depth = m.still_water_depth;
  const auto& a = m.gravity;  // 2D: a[2] is 0 (kept as hypot there: the 2D steered strokes stay as they were)
  const double g = m.dimension == 3 ? std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]) : std::hypot(a[0], a[1]);
  const PaddleSetting setting = paddle_setting(p.flap, p.second_order, wave_height, period, depth, g);
  PaddleDrive& d = s.paddles[paddle];
  d = steer_drive(d, s.time, setting.omega, 0.5 * setting.stroke, setting.second_order_amplitude,
                  transition_time(d, s.time, setting.omega));
  std::vector<std::string> warnings;
  paddle_wave_warnings("paddle " + std::to_string(paddle + 1) + ": ", wave_height, setting, depth, p.second_order,
                       warnings);
  return warnings;
}

}  // namespace flotsam
