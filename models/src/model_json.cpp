// Model → JSON (see model_json.hpp).
#include "sinew/models/model_json.hpp"

namespace sinew::models {
namespace {

using nlohmann::json;

json frameJson(const OffsetFrame& f) {
  return {{"name", f.name}, {"body", f.body}, {"translation", f.translation}, {"orientation", f.orientation}};
}

json paramsJson(const MuscleParams& p, MuscleType type) {
  json j = {{"max_isometric_force", p.max_isometric_force},
            {"optimal_fiber_length", p.optimal_fiber_length},
            {"tendon_slack_length", p.tendon_slack_length},
            {"pennation_angle_at_optimal", p.pennation_angle_at_optimal},
            {"max_contraction_velocity", p.max_contraction_velocity},
            {"activation_time_constant", p.activation_time_constant},
            {"deactivation_time_constant", p.deactivation_time_constant},
            {"minimum_activation", p.minimum_activation},
            {"default_activation", p.default_activation},
            {"default_fiber_length", p.default_fiber_length},
            {"ignore_tendon_compliance", p.ignore_tendon_compliance},
            {"ignore_activation_dynamics", p.ignore_activation_dynamics}};
  if (type == MuscleType::Thelen2003Deprecated) {
    j["Vmax0"] = p.Vmax0;
    j["damping"] = p.damping;
  }
  if (type == MuscleType::Thelen2003 || type == MuscleType::Thelen2003Deprecated) {
    j["FmaxTendonStrain"] = p.FmaxTendonStrain;
    j["FmaxMuscleStrain"] = p.FmaxMuscleStrain;
    j["KshapeActive"] = p.KshapeActive;
    j["KshapePassive"] = p.KshapePassive;
    j["Af"] = p.Af;
    j["Flen"] = p.Flen;
    j["fv_linear_extrap_threshold"] = p.fv_linear_extrap_threshold;
    j["maximum_pennation_angle"] = p.maximum_pennation_angle;
  } else {
    j["fiber_damping"] = p.fiber_damping;
    j["tendon_strain_at_one_norm_force"] = p.tendon_strain_at_one_norm_force;
  }
  return j;
}

json wrapJson(const WrapObject& w) {
  json j = {{"name", w.name},
            {"type", wrapShapeName(w.shape)},
            {"body", w.body},
            {"translation", w.translation},
            {"xyz_body_rotation", w.xyz_body_rotation},
            {"quadrant", w.quadrant},
            {"active", w.active}};
  switch (w.shape) {
    case WrapShape::Cylinder:
      j["radius"] = w.radius;
      j["length"] = w.length;
      break;
    case WrapShape::Sphere:
      j["radius"] = w.radius;
      break;
    case WrapShape::Ellipsoid:
      j["dimensions"] = w.dimensions;
      break;
    case WrapShape::Torus:
      j["inner_radius"] = w.inner_radius;
      j["outer_radius"] = w.outer_radius;
      break;
  }
  return j;
}

}  // namespace

json toJson(const Model& model) {
  json j;
  j["name"] = model.name;
  j["source_file"] = model.source_file;
  j["format_version"] = model.format_version;
  j["gravity"] = model.gravity;
  j["ground"] = model.ground_name;

  json bodies = json::array();
  for (const auto& b : model.bodies) {
    bodies.push_back({{"name", b.name}, {"mass", b.mass}, {"mass_center", b.com}, {"inertia", b.inertia}});
  }
  j["bodies"] = bodies;

  json joints = json::array();
  json coords = json::array();
  for (const auto& jt : model.joints) {
    json o = {{"name", jt.name},
              {"type", jointTypeName(jt.type)},
              {"source_type", jt.source_type},
              {"parent_body", jt.parent_frame.body},
              {"child_body", jt.child_frame.body},
              {"parent_frame", frameJson(jt.parent_frame)},
              {"child_frame", frameJson(jt.child_frame)},
              {"coordinate", jt.coordinate ? json(jt.coordinate->name) : json(nullptr)}};
    if (jt.type == JointType::Pin || jt.type == JointType::Slider) o["axis"] = jt.axis;
    if (jt.type == JointType::Ball || jt.type == JointType::Free) {
      json names = json::array();
      for (const Coordinate& c : jt.coordinates) names.push_back(c.name);
      o["coordinates"] = names;
    }
    if (jt.type == JointType::Custom) {
      json names = json::array(), axes = json::array();
      for (const Coordinate& c : jt.coordinates) names.push_back(c.name);
      for (const TransformAxis& ax : jt.spatial)
        axes.push_back({{"coordinate", ax.coordinate.empty() ? json(nullptr) : json(ax.coordinate)},
                        {"axis", ax.axis},
                        {"function", ax.function ? json(ax.function->typeName()) : json("Constant")}});
      o["coordinates"] = names;
      o["spatial_transform"] = axes;
    }
    joints.push_back(o);
    for (const Coordinate* cp : jt.allCoordinates()) {
      const Coordinate& c = *cp;
      coords.push_back({{"name", c.name},
                        {"joint", jt.name},
                        {"motion_type", c.rotational ? "rotational" : "translational"},
                        {"default_value", c.default_value},
                        {"default_speed", c.default_speed},
                        {"range", {c.range_min, c.range_max}},
                        {"clamped", c.clamped},
                        {"locked", c.locked}});
    }
  }
  j["joints"] = joints;
  j["coordinates"] = coords;

  json muscles = json::array();
  for (const auto& m : model.muscles) {
    json path = json::array();
    for (const auto& p : m.path) path.push_back({{"name", p.name}, {"body", p.body}, {"location", p.location}});
    json wraps = json::array();
    for (const auto& w : m.wraps) {
      wraps.push_back({{"name", w.name}, {"wrap_object", w.wrap_object}, {"method", w.method}, {"range", w.range}});
    }
    muscles.push_back({{"name", m.name},
                       {"type", muscleTypeName(m.type)},
                       {"params", paramsJson(m.params, m.type)},
                       {"min_control", m.min_control},
                       {"max_control", m.max_control},
                       {"applies_force", m.applies_force},
                       {"path", path},
                       {"wraps", wraps}});
  }
  j["muscles"] = muscles;

  json wraps = json::array();
  for (const auto& w : model.wrap_objects) wraps.push_back(wrapJson(w));
  j["wrap_objects"] = wraps;

  json acts = json::array();
  for (const auto& a : model.actuators) {
    acts.push_back({{"name", a.name},
                    {"coordinate", a.coordinate},
                    {"optimal_force", a.optimal_force},
                    {"min_control", a.min_control},
                    {"max_control", a.max_control},
                    {"applies_force", a.applies_force}});
  }
  j["actuators"] = acts;

  json markers = json::array();
  for (const auto& mk : model.markers) markers.push_back({{"name", mk.name}, {"body", mk.body}, {"location", mk.location}});
  j["markers"] = markers;
  j["warnings"] = model.warnings;
  return j;
}

}  // namespace sinew::models
