// Draws the water of a 3D frame as water_3d.hpp builds it: the free surface
// as lit triangles (per-vertex normal, Blinn-Phong: ambient + Lambert
// diffuse + a specular highlight, Blinn 1977), coloured by the field's table
// entries or plain water blue; and the slice as one quad textured with the
// field and S at the lattice points (linear filtering), unlit, in the
// field's colours where S >= 1/2 and not drawn elsewhere, as the 2D smooth
// field. Depth-tested, no blending. Part of Scene3dPass; needs a current GL
// 3.3 context.
#pragma once

#include "camera.hpp"
#include "frame_style.hpp"
#include "water_3d.hpp"

namespace flotsam::render {

// Colours and shading of the surface (tests check them)
inline constexpr Rgb kPlainWaterColor{50, 150, 185};
inline constexpr float kSurfaceSpecular = 0.35f;   // weight of the highlight
inline constexpr float kSurfaceShininess = 40.0f;  // Blinn-Phong exponent

class WaterPass3d {
 public:
  WaterPass3d();
  WaterPass3d(const WaterPass3d&) = delete;
  WaterPass3d& operator=(const WaterPass3d&) = delete;
  ~WaterPass3d();

  // view, proj: the camera's matrices; lut: the colour table texture (unit 0)
  void draw(const WaterPicture3d& water, const FrameStyle& style, const CameraPose& pose, const Mat4& view,
            const Mat4& proj, unsigned lut);

 private:
  // GL names (GLuint)
  unsigned surface_program_ = 0, slice_program_ = 0;
  unsigned surface_vao_ = 0, surface_vbo_ = 0, slice_vao_ = 0, slice_vbo_ = 0, slice_tex_ = 0;
};

}  // namespace flotsam::render
