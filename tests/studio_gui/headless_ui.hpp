// A headless ImGui context for driving StudioApp in tests: display size
// 1280x800, a font atlas, the key map; frames with keys or the mouse.
#pragma once

#include "imgui.h"
#include "studio_app.hpp"

namespace flotsam::studio::test {

constexpr int kSpace = 32, kDelete = 261, kEscape = 256;  // GLFW's codes, as the GLFW backend maps them

// A headless ImGui context: display size, font atlas, key map
class Headless {
 public:
  Headless() {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    io.DisplaySize = ImVec2(1280, 800);
    io.DeltaTime = 1.0f / 60.0f;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);
    io.KeyMap[ImGuiKey_Space] = kSpace;
    io.KeyMap[ImGuiKey_Delete] = kDelete;
    io.KeyMap[ImGuiKey_Escape] = kEscape;
  }
  ~Headless() { ImGui::DestroyContext(); }

  // One frame with the mouse at window pixel (x, y), the left button down or up
  void mouse(StudioApp& app, float x, float y, bool down) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    io.MouseDown[0] = down;
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
  }

  void frame(StudioApp& app, int key = -1, bool ctrl = false) {
    ImGuiIO& io = ImGui::GetIO();
    if (key >= 0) io.KeysDown[key] = true;
    io.KeyCtrl = ctrl;
    ImGui::NewFrame();
    app.frame();
    ImGui::Render();
    app.draw_viewport(800);
    if (key >= 0) {  // release in the next frame
      io.KeysDown[key] = false;
      io.KeyCtrl = false;
      ImGui::NewFrame();
      app.frame();
      ImGui::Render();
    }
  }
};

}  // namespace flotsam::studio::test
