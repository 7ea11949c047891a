// The steering panel: live parameters of a running case (sim/steer.hpp).
#include <algorithm>
#include <cstdio>
#include <string>

#include "imgui.h"
#include "panel_common.hpp"
#include "studio_app.hpp"

namespace flotsam::studio {

// Steering (live): the run's knobs (CFL, viscosity, output interval, end
// time) and each paddle's waves, sent to the running session without a restart
void StudioApp::steering_controls() {
  const session::Status& st = frame_->status;
  if (ImGui::CollapsingHeader("Steering (live)", ImGuiTreeNodeFlags_DefaultOpen)) {
    struct Knob {
      const char* label;
      const char* key;
      double value, lo, hi;
    };
    Knob knobs[] = {{"CFL", "fluid.cfl", st.cfl, 0.05, 0.5},
                    {"viscosity alpha", "fluid.viscosity.alpha", st.alpha, 0.0, 0.2},
                    {"output interval (s)", "case.output_interval", st.output_interval, 0.001, 0.2},
                    {"end time (s)", "case.end_time", st.end_time, 0.01, 20.0}};
    static_assert(sizeof(knobs) / sizeof(knobs[0]) == 4);
    for (Knob& k : knobs) {
      ImGui::SetNextItemWidth(170.0f);
      ImGui::SliderScalar(k.label, ImGuiDataType_Double, &k.value, &k.lo, &k.hi, "%.4g");
      if (ImGui::IsItemDeactivatedAfterEdit()) steer(k.key, number_text(k.value));
    }
    paddle_steering();
  }
}

// A height and a period slider per paddle: the paddle glides to the new waves
// over one wave of the longer period, the run goes on (sim/steer.hpp)
void StudioApp::paddle_steering() {
  const session::Status& st = frame_->status;
  if (st.paddles.empty()) return;
  const double depth = std::max(1e-3, editor_.scene().tank.water_depth);
  for (std::size_t i = 0; i < st.paddles.size(); ++i) {
    if (!st.paddles[i].steerable) {
      ImGui::TextDisabled("paddle%zu: an irregular sea (Tp %.4g s), not steered", i + 1, st.paddles[i].period);
      continue;
    }
    ImGui::PushID(static_cast<int>(i));
    double h = st.paddles[i].wave_height, t = st.paddles[i].period;
    const double h_lo = 0.001, h_hi = std::max(h, 0.5 * depth), t_lo = 0.2, t_hi = std::max(t, 10.0);
    char label[64];
    std::snprintf(label, sizeof label, "paddle%zu height (m)", i + 1);
    ImGui::SetNextItemWidth(170.0f);
    ImGui::SliderScalar(label, ImGuiDataType_Double, &h, &h_lo, &h_hi, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) steer("paddle." + std::to_string(i) + ".wave_height", number_text(h));
    std::snprintf(label, sizeof label, "paddle%zu period (s)", i + 1);
    ImGui::SetNextItemWidth(170.0f);
    ImGui::SliderScalar(label, ImGuiDataType_Double, &t, &t_lo, &t_hi, "%.4g");
    if (ImGui::IsItemDeactivatedAfterEdit()) steer("paddle." + std::to_string(i) + ".period", number_text(t));
    ImGui::PopID();
  }
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("a paddle glides to new waves over one wave of the longer period, the run goes on");
  ImGui::PopTextWrapPos();
}

}  // namespace flotsam::studio
