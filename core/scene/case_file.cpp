// Loading a case: read the file, parse TOML, apply --set, read through the
// descriptors, validate.
#include "scene/case_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <toml++/toml.h>

#include "scene/load_context.hpp"
#include "scene/overrides.hpp"
#include "scene/read_scene.hpp"
#include "scene/scene_numerics.hpp"
#include "scene/validate.hpp"

namespace flotsam {
namespace {

// Mesh files are written relative to the case file: resolve them against its folder.
void resolve_files(Scene& scene, const std::string& source_name) {
  const std::filesystem::path folder = std::filesystem::path(source_name).parent_path();
  for (BodySpec& b : scene.bodies) {
    if (b.shape.type != ShapeType::mesh) continue;
    b.shape.resolved_file = (folder / b.shape.file).lexically_normal().string();
  }
}

}  // namespace

Scene load_case_string(std::string_view text, std::string_view source_name,
                       const std::vector<std::string>& overrides) {
  const std::string name(source_name);
  LoadContext ctx(name);
  toml::table root;
  try {
    root = toml::parse(text, std::string_view(name));
  } catch (const toml::parse_error& e) {
    throw CaseError(name, static_cast<int>(e.source().begin.line),
                    static_cast<int>(e.source().begin.column), "", std::string(e.description()));
  }
  apply_overrides(root, overrides, ctx);
  // The numerical keys the case leaves out follow what the scene contains:
  // its kind from the other tables, that kind's settings under its [fluid]
  NumericsChoice numerics;
  Scene scene = read_scene(root, ctx, [&numerics](Scene& s) {
    numerics = classify_numerics(s);
    set_numerical_defaults(s.fluid, s, numerics);
  });
  const toml::table* fluid = root["fluid"].as_table();
  record_numerical_defaults(numerics, scene.fluid, scene, [fluid](std::string_view key) {
    if (fluid == nullptr) return false;
    const auto dot = key.find('.');
    if (dot == std::string_view::npos) return fluid->contains(key);
    const toml::table* inner = (*fluid)[key.substr(0, dot)].as_table();
    return inner != nullptr && inner->contains(key.substr(dot + 1));
  });
  scene.numerics = std::move(numerics);
  validate_scene(scene, ctx);
  resolve_files(scene, name);
  scene.source_path = name;
  scene.source_text = std::string(text);
  return scene;
}

// The whole file as bytes; a clear error if it cannot be read.
Scene load_case_file(const std::string& path, const std::vector<std::string>& overrides) {
  std::error_code ec;
  std::string why;
  if (!std::filesystem::exists(path, ec)) {
    why = "no such file";
  } else if (std::filesystem::is_directory(path, ec)) {
    why = "it is a directory";
  }
  std::ifstream in(path, std::ios::binary);
  if (why.empty() && !in) why = "it cannot be read";
  std::ostringstream text;
  if (why.empty()) {
    text << in.rdbuf();
    if (in.bad()) why = "reading it failed";
  }
  if (!why.empty()) throw CaseError(path, 0, 0, "", "cannot open case file '" + path + "' (" + why + ")");
  return load_case_string(text.str(), path, overrides);
}

}  // namespace flotsam
