// Parameter descriptors: one description of every case-file key drives the
// loader, save_case and the studio's inspector. Each TOML table has a table of
// Param<T> (key, kind, accessor into T, range, unit, description, choices);
// defaults come from a default-constructed T. All tables are const data
// returned by functions; nothing here is global or mutable. A key may belong
// to 2D cases, 3D cases or both (ParamMeta::dimensions); two descriptors of
// one table may share a key for different dimensions (body.dofs).
#pragma once

#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "scene/scene.hpp"

namespace flotsam {

// How a value is written in a case file (and which widget edits it).
enum class ParamKind {
  number,       // double; integers accepted
  integer,      // int
  boolean,      // true | false
  string,       // any text
  enumeration,  // one name from `choices`
  vec2,         // [x, y]; a spatial one (ParamMeta::spatial) is [x, y, z] in a 3D case
  flags,        // array of names from `choices`, e.g. dofs = ["x", "rotation"]
  vec2_list,    // array of [x, y] points
};

// Allowed values of a number, integer or of each vec2 component.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_open = false;  // true: value > min; false: value >= min
  bool max_open = false;  // true: value < max; false: value <= max

  constexpr bool contains(double v) const {
    const bool above = min_open ? v > min : v >= min;
    const bool below = max_open ? v < max : v <= max;
    return above && below;
  }
  constexpr bool unbounded() const {
    return min == -std::numeric_limits<double>::infinity() &&
           max == std::numeric_limits<double>::infinity();
  }
};
constexpr Range positive() { return {.min = 0.0, .min_open = true}; }
constexpr Range non_negative() { return {.min = 0.0}; }
constexpr Range at_least(double lo) { return {.min = lo}; }
constexpr Range closed(double lo, double hi) { return {.min = lo, .max = hi}; }
constexpr Range open_closed(double lo, double hi) {
  return {.min = lo, .max = hi, .min_open = true};
}
constexpr Range open(double lo, double hi) {
  return {.min = lo, .max = hi, .min_open = true, .max_open = true};
}

// A typed reference to an enum field, with the enum erased to its index
// (which is the index into the parameter's `choices`).
struct EnumRef {
  void* object = nullptr;
  int (*get)(const void*) = nullptr;
  void (*set)(void*, int) = nullptr;

  template <class E>
  static EnumRef of(E* field) {
    return {field, [](const void* p) { return static_cast<int>(*static_cast<const E*>(p)); },
            [](void* p, int v) { *static_cast<E*>(p) = static_cast<E>(v); }};
  }
  int value() const { return get(object); }
  void assign(int v) const { set(object, v); }
};

// A reference to one field of a scene struct; the alternative matches the kind.
using FieldRef = std::variant<double*, std::optional<double>*, int*, bool*, std::string*, EnumRef,
                              Vec2d*, std::optional<Vec2d>*, Vec3d*, std::optional<Vec3d>*,
                              std::span<bool>, std::vector<Vec2d>*>;

// Bits of ParamMeta::dimensions and ParamMeta::choice_dimensions.
inline constexpr unsigned in_2d = 0b01;
inline constexpr unsigned in_3d = 0b10;
inline constexpr unsigned in_both = in_2d | in_3d;
// The bit of a dimension (2 or 3).
constexpr unsigned dimension_bit(int dimension) { return dimension == 3 ? in_3d : in_2d; }

// The part of a descriptor that does not depend on the struct type.
struct ParamMeta {
  std::string_view key{};        // TOML key; "shape.diameter" is `diameter` in inline table `shape`
  std::string_view unit{};       // SI unit, "" if none
  std::string_view description{};  // one line
  Range range{};                 // numbers, integers, vec2 components
  std::span<const std::string_view> choices{};  // enumeration / flags names (index = value)
  bool required = false;         // must be given (when it applies)
  bool selector = false;         // this enumeration picks which keys of its table apply
  unsigned applies_to = ~0u;     // bit i: applies when the table's selector is choice i
  unsigned dimensions = in_both; // in_2d, in_3d or both: the cases the key belongs to
  std::span<const unsigned> choice_dimensions{};  // per choice (same order); empty: all in both
  std::string_view dimension_hint{};  // what the other dimension takes instead, for messages
  // Filled in from the field's type by param<>():
  ParamKind kind = ParamKind::number;
  bool optional = false;         // std::optional field: absent key = not set
  bool spatial = false;          // vec2 of a Vec3d field: as many components as the case has dimensions
};

// A descriptor for a field of T.
template <class T>
struct Param : ParamMeta {
  using object_type = T;
  FieldRef (*ref)(T&) = nullptr;
};

// A descriptor bound to one object: what the loader, saver and inspector use.
struct BoundParam {
  const ParamMeta* meta;
  FieldRef ref;
};

template <class T>
std::vector<BoundParam> bind(T& object, std::span<const Param<T>> params) {
  std::vector<BoundParam> out;
  out.reserve(params.size());
  for (const Param<T>& p : params) out.push_back({&p, p.ref(object)});
  return out;
}

// Whether a key, or its choice i, belongs to cases of this dimension (2 or 3).
constexpr bool in_dimension(const ParamMeta& m, int dimension) {
  return (m.dimensions & dimension_bit(dimension)) != 0;
}
constexpr bool choice_in_dimension(const ParamMeta& m, std::size_t i, int dimension) {
  return i >= m.choice_dimensions.size() || (m.choice_dimensions[i] & dimension_bit(dimension)) != 0;
}

// The descriptors of a dimension bound to one object (save_case, the inspector).
template <class T>
std::vector<BoundParam> bind(T& object, std::span<const Param<T>> params, int dimension) {
  std::vector<BoundParam> out;
  for (const Param<T>& p : params) {
    if (in_dimension(p, dimension)) out.push_back({&p, p.ref(object)});
  }
  return out;
}

// "shape.diameter" -> group "shape", leaf "diameter"; "spacing" -> "", "spacing".
std::string_view key_group(std::string_view key);
std::string_view key_leaf(std::string_view key);

// The selector enumeration of a group (e.g. shape.type for shape.*), if any.
const BoundParam* selector_of(std::span<const BoundParam> params, std::string_view group);

// Whether p applies given the current value of its group's selector.
bool param_applies(std::span<const BoundParam> params, const BoundParam& p);

// The bits for applies_to: only(ShapeType::wedge, ShapeType::box).
template <class... E>
constexpr unsigned only(E... choices) {
  return ((1u << static_cast<unsigned>(choices)) | ...);
}

namespace detail {
template <class M>
struct member_traits;
template <class C, class V>
struct member_traits<V C::*> {
  using object = C;
};
template <auto First>
using object_of = typename member_traits<decltype(First)>::object;

template <class V>
struct is_optional : std::false_type {};
template <class V>
struct is_optional<std::optional<V>> : std::true_type {};

template <class V>
struct is_bool_array : std::false_type {};
template <std::size_t N>
struct is_bool_array<std::array<bool, N>> : std::true_type {};

template <class V>
constexpr ParamKind kind_for() {
  if constexpr (std::is_same_v<V, double> || std::is_same_v<V, std::optional<double>>) {
    return ParamKind::number;
  } else if constexpr (std::is_same_v<V, int>) {
    return ParamKind::integer;
  } else if constexpr (std::is_same_v<V, bool>) {
    return ParamKind::boolean;
  } else if constexpr (std::is_same_v<V, std::string>) {
    return ParamKind::string;
  } else if constexpr (std::is_enum_v<V>) {
    return ParamKind::enumeration;
  } else if constexpr (std::is_same_v<V, Vec2d> || std::is_same_v<V, std::optional<Vec2d>> ||
                       std::is_same_v<V, Vec3d> || std::is_same_v<V, std::optional<Vec3d>>) {
    return ParamKind::vec2;
  } else if constexpr (is_bool_array<V>::value) {
    return ParamKind::flags;
  } else {
    static_assert(std::is_same_v<V, std::vector<Vec2d>>, "unsupported parameter type");
    return ParamKind::vec2_list;
  }
}

template <class V>
FieldRef to_ref(V& v) {
  if constexpr (std::is_enum_v<V>) {
    return EnumRef::of(&v);
  } else if constexpr (is_bool_array<V>::value) {
    return std::span<bool>(v);
  } else {
    return FieldRef(&v);
  }
}

// t.*First.*Rest... as a FieldRef.
template <auto First, auto... Rest>
FieldRef field_ref(object_of<First>& t) {
  return to_ref(((t.*First) .* ... .* Rest));
}
}  // namespace detail

// param<&FluidSettings::spacing>({...}) or, for a nested struct,
// param<&FluidSettings::viscosity, &ViscositySettings::alpha>({...}).
template <auto First, auto... Rest>
constexpr Param<detail::object_of<First>> param(ParamMeta meta) {
  using Object = detail::object_of<First>;
  using Value = std::remove_cvref_t<decltype(((std::declval<Object&>().*First) .* ... .* Rest))>;
  meta.kind = detail::kind_for<Value>();
  meta.optional = detail::is_optional<Value>::value;
  meta.spatial = std::is_same_v<Value, Vec3d> || std::is_same_v<Value, std::optional<Vec3d>>;
  return Param<Object>{meta, &detail::field_ref<First, Rest...>};
}

// Descriptor tables, one per case-file table.
std::span<const Param<CaseSettings>> case_parameters();
std::span<const Param<FluidSettings>> fluid_parameters();
std::span<const Param<TankSettings>> tank_parameters();
std::span<const Param<WaterBlock>> water_parameters();
std::span<const Param<InitialFlow>> initial_flow_parameters();
std::span<const Param<BodySpec>> body_parameters();
std::span<const Param<MooringSpec>> mooring_parameters();
std::span<const Param<PtoSpec>> pto_parameters();
std::span<const Param<HingeSpec>> hinge_parameters();
std::span<const Param<PaddleSpec>> paddle_parameters();
std::span<const Param<DampingZoneSpec>> damping_zone_parameters();
std::span<const Param<BeachSpec>> beach_parameters();
std::span<const Param<GaugeSpec>> gauge_parameters();
std::span<const Param<ProbeSpec>> probe_parameters();
std::span<const Param<ReferenceSpec>> reference_parameters();
std::span<const Param<ViewSpec>> view_parameters();

// A case-file table: [name] (single or optional) or [[name]] (array).
enum class TableForm { single, optional, array };
struct TableInfo {
  std::string_view name;
  std::string_view description;
};

// Calls visit(info, member, params) for every table of the scene, in file
// order; member is T&, std::optional<T>& or std::vector<T>&.
template <class Visitor>
void for_each_table(Scene& s, Visitor&& visit) {
  visit(TableInfo{"case", "run length and output"}, s.case_settings, case_parameters());
  visit(TableInfo{"fluid", "fluid properties and numerics"}, s.fluid, fluid_parameters());
  visit(TableInfo{"tank", "the tank and its still water"}, s.tank, tank_parameters());
  visit(TableInfo{"water", "extra blocks of water"}, s.water, water_parameters());
  visit(TableInfo{"initial_flow", "analytic initial velocity field"}, s.initial_flow,
        initial_flow_parameters());
  visit(TableInfo{"body", "rigid bodies"}, s.bodies, body_parameters());
  visit(TableInfo{"mooring", "mooring lines"}, s.moorings, mooring_parameters());
  visit(TableInfo{"paddle", "wave paddles"}, s.paddles, paddle_parameters());
  visit(TableInfo{"damping_zone", "velocity damping zones"}, s.damping_zones,
        damping_zone_parameters());
  visit(TableInfo{"beach", "a fixed sloping bottom"}, s.beach, beach_parameters());
  visit(TableInfo{"gauge", "wave gauges"}, s.gauges, gauge_parameters());
  visit(TableInfo{"probe", "pressure probes"}, s.probes, probe_parameters());
  visit(TableInfo{"reference", "what the case's error is measured against"}, s.reference, reference_parameters());
  visit(TableInfo{"view", "the camera of the run's pictures (3D)"}, s.view, view_parameters());
  visit(TableInfo{"pto", "power take-offs on bodies' degrees of freedom"}, s.ptos, pto_parameters());
  visit(TableInfo{"hinge", "bodies pinned at a point, turning about it"}, s.hinges, hinge_parameters());
}

// The same tables with the struct types erased: for key look-ups and lists.
struct TableSchema {
  TableInfo info;
  TableForm form = TableForm::single;
  std::vector<const ParamMeta*> params;

  const ParamMeta* find(std::string_view key) const;
  bool has_name_key() const { return find("name") != nullptr; }
};
std::vector<TableSchema> case_schema();

// The inline tables inside a table (e.g. "viscosity", "shape"): key prefixes.
std::vector<std::string_view> subtable_names(const TableSchema& table);

}  // namespace flotsam
