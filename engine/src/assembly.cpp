// Model assembly: sinew::models::Model -> Simbody MultibodySystem.
#include <sinew/engine/assembly.hpp>
#include <sinew/engine/errors.hpp>

#include <cmath>
#include <sstream>

namespace sinew::engine {

namespace {

std::string where(const models::Model& m) {
  return m.source_file.empty() ? "model '" + m.name + "'" : m.source_file;
}

// Mass properties about the body origin from mass, COM and inertia about the
// COM (both in the body frame): parallel-axis shift I_o = I_c + m (|c|^2 1 - c c^T).
SimTK::MassProperties massProperties(const models::Body& b, const std::string& file) {
  const auto& I = b.inertia;  // Ixx Iyy Izz Ixy Ixz Iyz about COM
  if (!(b.mass >= 0) || !std::isfinite(b.mass))
    throw ModelError(file + ": body '" + b.name + "': mass must be finite and >= 0");
  for (double v : I)
    if (!std::isfinite(v)) throw ModelError(file + ": body '" + b.name + "': non-finite inertia");
  const SimTK::Vec3 com = toVec3(b.com);
  const SimTK::Inertia I_c(SimTK::Vec3(I[0], I[1], I[2]), SimTK::Vec3(I[3], I[4], I[5]));
  const SimTK::Inertia I_o = I_c.shiftFromMassCenter(com, b.mass);
  return SimTK::MassProperties(b.mass, com, I_o);
}

SimTK::Transform offsetTransform(const models::OffsetFrame& f) {
  return SimTK::Transform(bodyFixedXYZ(f.orientation), toVec3(f.translation));
}

}  // namespace

SimTK::Rotation bodyFixedXYZ(const models::Vec3& a) {
  return SimTK::Rotation(SimTK::BodyRotationSequence, a[0], SimTK::XAxis, a[1], SimTK::YAxis, a[2],
                         SimTK::ZAxis);
}

Assembly::Assembly(const models::Model& model)
    : model_(model), system_(), matter_(system_), forces_(system_) {
  const std::string file = where(model_);
  gravity_ = std::make_unique<SimTK::Force::Gravity>(forces_, matter_, toVec3(model_.gravity));

  body_names_.push_back(model_.ground_name);
  body_index_[model_.ground_name] = 0;
  if (model_.ground_name != "ground") body_index_["ground"] = 0;

  for (const auto& j : model_.joints) {
    const std::string jwhere = file + ": joint '" + j.name + "'";
    auto pit = body_index_.find(j.parent_frame.body);
    if (pit == body_index_.end())
      throw ModelError(jwhere + ": parent body '" + j.parent_frame.body +
                       "' is not ground or the child of an earlier joint (joints must be in tree order)");
    const std::string& child = j.child_frame.body;
    if (body_index_.count(child))
      throw ModelError(jwhere + ": child body '" + child + "' already has a joint (loops are not supported)");
    const models::Body* body = model_.findBody(child);
    if (!body) throw ModelError(jwhere + ": child body '" + child + "' is not in the BodySet");

    JointInfo info;
    info.name = j.name;
    info.parent_body = j.parent_frame.body;
    info.child_body = child;
    info.parent_frame_name = j.parent_frame.name;
    info.child_frame_name = j.child_frame.name;
    info.X_P_offset = offsetTransform(j.parent_frame);
    info.X_B_offset = offsetTransform(j.child_frame);
    info.parent_mobod = SimTK::MobilizedBodyIndex(pit->second);

    SimTK::Vec3 axis = toVec3(j.axis);
    const double axis_norm = axis.norm();
    if (j.type != models::JointType::Weld && !(axis_norm > 1e-12 && std::isfinite(axis_norm)))
      throw ModelError(jwhere + ": joint axis must be a non-zero finite vector");

    SimTK::MobilizedBody& parent = matter_.updMobilizedBody(info.parent_mobod);
    const SimTK::Body::Rigid rigid(massProperties(*body, file));
    // F and M frames: the joint offset frames turned so that the mobilizer's own axis
    // (z for Pin, x for Slider) lies along the OpenSim joint axis.
    const auto alignMobilizerAxis = [&](const SimTK::CoordinateAxis& mobilizer_axis) {
      const SimTK::Transform X_OJ(SimTK::Rotation(SimTK::UnitVec3(axis), mobilizer_axis));
      info.X_PF = info.X_P_offset * X_OJ;
      info.X_BM = info.X_B_offset * X_OJ;
    };
    SimTK::MobilizedBodyIndex idx;
    switch (j.type) {
      case models::JointType::Weld: {
        info.X_PF = info.X_P_offset;
        info.X_BM = info.X_B_offset;
        SimTK::MobilizedBody::Weld mb(parent, info.X_PF, rigid, info.X_BM);
        idx = mb.getMobilizedBodyIndex();
        break;
      }
      case models::JointType::Pin: {
        alignMobilizerAxis(SimTK::ZAxis);  // Simbody's Pin rotates about z of F and M
        SimTK::MobilizedBody::Pin mb(parent, info.X_PF, rigid, info.X_BM);
        idx = mb.getMobilizedBodyIndex();
        break;
      }
      case models::JointType::Slider: {
        alignMobilizerAxis(SimTK::XAxis);  // Simbody's Slider translates along x of F
        SimTK::MobilizedBody::Slider mb(parent, info.X_PF, rigid, info.X_BM);
        idx = mb.getMobilizedBodyIndex();
        break;
      }
    }
    if (j.type != models::JointType::Weld && !j.coordinate)
      throw ModelError(jwhere + ": a Pin/Slider joint needs a coordinate");
    if (j.type == models::JointType::Weld && j.coordinate)
      throw ModelError(jwhere + ": a Weld joint cannot have coordinate '" + j.coordinate->name + "'");
    info.mobod = idx;
    if (static_cast<int>(idx) != static_cast<int>(body_names_.size()))
      throw ModelError(jwhere + ": internal body numbering mismatch");
    body_names_.push_back(child);
    body_index_[child] = idx;

    if (j.coordinate) {
      const auto& c = *j.coordinate;
      if (findCoordinate(c.name) >= 0)
        throw ModelError(jwhere + ": coordinate '" + c.name + "' is defined twice");
      CoordinateInfo ci;
      ci.name = c.name;
      ci.joint = j.name;
      ci.mobod = idx;
      ci.rotational = c.rotational;
      ci.default_value = c.default_value;
      ci.range_min = c.range_min;
      ci.range_max = c.range_max;
      info.coordinate = static_cast<int>(coordinates_.size());
      coordinates_.push_back(ci);
    }
    joints_.push_back(info);
  }
  for (const auto& b : model_.bodies)
    if (!body_index_.count(b.name))
      throw ModelError(file + ": body '" + b.name + "' has no joint connecting it to ground");
}

void Assembly::finalize() {
  if (finalized_) return;
  system_.realizeTopology();
  SimTK::State s = system_.getDefaultState();
  system_.realizeModel(s);
  for (auto& c : coordinates_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(c.mobod);
    c.q_index = mb.getFirstQIndex(s);
    c.u_index = mb.getFirstUIndex(s);
    s.updQ()[c.q_index] = c.default_value;
  }
  s.updU() = 0;
  // Stored unrealized beyond Model: Simbody 3.7 state copies do not carry
  // position-kinematics cache validity, so each user realizes its own copy.
  default_state_ = s;
  finalized_ = true;
}

const SimTK::State& Assembly::defaultState() const {
  if (!finalized_) throw std::logic_error("Assembly::defaultState() before finalize()");
  return default_state_;
}

SimTK::MobilizedBodyIndex Assembly::bodyIndex(const std::string& name, const std::string& what_for) const {
  auto it = body_index_.find(name);
  if (it == body_index_.end())
    throw ModelError(where(model_) + ": " + what_for + ": unknown body '" + name + "'");
  return SimTK::MobilizedBodyIndex(it->second);
}

int Assembly::findBody(const std::string& name) const {
  auto it = body_index_.find(name);
  return it == body_index_.end() ? -1 : it->second;
}

int Assembly::findCoordinate(const std::string& name) const {
  for (size_t i = 0; i < coordinates_.size(); ++i)
    if (coordinates_[i].name == name) return static_cast<int>(i);
  return -1;
}

int Assembly::findJoint(const std::string& name) const {
  for (size_t i = 0; i < joints_.size(); ++i)
    if (joints_[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace sinew::engine
