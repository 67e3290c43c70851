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

// A models::Function of at most one coordinate as a SimTK::Function (what
// MobilizedBody::FunctionBased evaluates, with first and second derivatives).
class FunctionAdapter final : public SimTK::Function {
 public:
  FunctionAdapter(models::FunctionPtr f, int nargs) : f_(std::move(f)), nargs_(nargs) {}
  double calcValue(const SimTK::Vector& x) const override { return f_ ? f_->value(nargs_ ? x[0] : 0.0) : 0.0; }
  double calcDerivative(const SimTK::Array_<int>& components, const SimTK::Vector& x) const override {
    const int order = static_cast<int>(components.size());
    if (!f_ || nargs_ == 0 || order < 1 || order > 2) return 0.0;
    return f_->derivative(x[0], order);
  }
  int getArgumentSize() const override { return nargs_; }
  int getMaxDerivativeOrder() const override { return 2; }

 private:
  models::FunctionPtr f_;
  int nargs_;
};

bool moves(const models::TransformAxis& a) {
  return !a.coordinate.empty() || (a.function && !(a.function->isConstant() && a.function->value(0.0) == 0.0));
}

// Simbody needs each triple of axes (rotations, translations) linearly
// independent. Axes of slots that do not move carry no motion, so they are
// replaced (in order) by unit vectors completing the moving ones, as OpenSim's
// SpatialTransform::constructIndependentAxes does. Throws if moving axes are dependent.
std::array<SimTK::Vec3, 3> independentAxes(const std::array<models::TransformAxis, 6>& sp, int first,
                                           const std::string& jwhere) {
  std::array<SimTK::Vec3, 3> ax;
  std::vector<SimTK::Vec3> basis;  // orthonormalised moving axes so far
  auto orthoAdd = [&](const SimTK::Vec3& v) {
    SimTK::Vec3 w = v;
    for (const auto& b : basis) w -= (~w * b) * b;
    const double n = w.norm();
    if (n < 1e-6) return false;
    basis.push_back(w / n);
    return true;
  };
  for (int k = 0; k < 3; ++k) {
    const auto& a = sp[size_t(first + k)];
    ax[size_t(k)] = toVec3(a.axis);
    if (moves(a) && !orthoAdd(ax[size_t(k)].normalize()))
      throw ModelError(jwhere + ": the moving " + std::string(first == 0 ? "rotation" : "translation") +
                       " axes are linearly dependent (axis " + std::to_string(k + 1) + ")");
  }
  for (int k = 0; k < 3; ++k) {
    const auto& a = sp[size_t(first + k)];
    if (moves(a)) continue;
    SimTK::Vec3 cand = ax[size_t(k)].norm() > 1e-12 ? ax[size_t(k)].normalize() : SimTK::Vec3(1, 0, 0);
    const SimTK::Vec3 units[4] = {cand, SimTK::Vec3(1, 0, 0), SimTK::Vec3(0, 1, 0), SimTK::Vec3(0, 0, 1)};
    for (const auto& u : units) {
      if (orthoAdd(u)) {
        ax[size_t(k)] = u;
        break;
      }
    }
  }
  return ax;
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
      case models::JointType::Custom: {
        info.X_PF = info.X_P_offset;
        info.X_BM = info.X_B_offset;
        idx = addFunctionBased(j, jwhere, parent, rigid, info);
        break;
      }
      case models::JointType::Ball:
      case models::JointType::Free: {
        // OpenSim BallJoint / FreeJoint: Simbody's Ball / Free between the offset
        // frames, with Euler angles (finalize): q = body-fixed X-Y-Z angles of M in F
        // (Free: then p_FM in F); u = w_FM in F (Free: then v_FM in F).
        const size_t want = j.type == models::JointType::Ball ? 3 : 6;
        if (j.coordinates.size() != want)
          throw ModelError(jwhere + ": a " + models::jointTypeName(j.type) + " joint needs " + std::to_string(want) +
                           " coordinates, got " + std::to_string(j.coordinates.size()));
        info.X_PF = info.X_P_offset;
        info.X_BM = info.X_B_offset;
        if (j.type == models::JointType::Ball) {
          SimTK::MobilizedBody::Ball mb(parent, info.X_PF, rigid, info.X_BM);
          idx = mb.getMobilizedBodyIndex();
        } else {
          SimTK::MobilizedBody::Free mb(parent, info.X_PF, rigid, info.X_BM);
          idx = mb.getMobilizedBodyIndex();
        }
        qdot_is_u_ = false;
        break;
      }
    }
    if (j.type == models::JointType::Custom || j.type == models::JointType::Ball ||
        j.type == models::JointType::Free) {
      info.mobod = idx;
      if (static_cast<int>(idx) != static_cast<int>(body_names_.size()))
        throw ModelError(jwhere + ": internal body numbering mismatch");
      body_names_.push_back(child);
      body_index_[child] = idx;
      info.coordinate = static_cast<int>(coordinates_.size());
      info.num_coordinates = static_cast<int>(j.coordinates.size());
      for (size_t k = 0; k < j.coordinates.size(); ++k) {
        addCoordinate(j.coordinates[k], jwhere, j.name, idx, int(k));
        // Ball / Free: u_k is an angular velocity component (Free translations: q̇ = u).
        coordinates_.back().qdot_is_u = j.type == models::JointType::Custom || k >= 3;
      }
      joints_.push_back(info);
      continue;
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
      info.coordinate = static_cast<int>(coordinates_.size());
      info.num_coordinates = 1;
      addCoordinate(*j.coordinate, jwhere, j.name, idx, 0);
    }
    joints_.push_back(info);
  }
  for (const auto& b : model_.bodies)
    if (!body_index_.count(b.name))
      throw ModelError(file + ": body '" + b.name + "' has no joint connecting it to ground");
  // Static optimization folds a coupler's rows with f'(q_i), which needs u = q̇.
  for (const auto& cp : model_.couplers) {
    std::vector<std::string> names = cp.independentNames();
    names.push_back(cp.dependent);
    for (const std::string& name : names) {
      const int c = findCoordinate(name);
      if (c >= 0 && !coordinates_[size_t(c)].qdot_is_u)
        throw ModelError(file + ": CoordinateCouplerConstraint '" + cp.name + "': coordinate '" + name +
                         "' is a rotation of " + coordinates_[size_t(c)].joint +
                         " (a Ball or Free joint, whose speeds are not the coordinates' rates): unsupported");
    }
  }
}

void Assembly::addCoordinate(const models::Coordinate& c, const std::string& jwhere, const std::string& joint,
                             SimTK::MobilizedBodyIndex mobod, int mobility) {
  if (findCoordinate(c.name) >= 0) throw ModelError(jwhere + ": coordinate '" + c.name + "' is defined twice");
  CoordinateInfo ci;
  ci.name = c.name;
  ci.joint = joint;
  ci.mobod = mobod;
  ci.mobility = mobility;
  ci.rotational = c.rotational;
  ci.default_value = c.default_value;
  ci.range_min = c.range_min;
  ci.range_max = c.range_max;
  coordinates_.push_back(ci);
}

SimTK::MobilizedBodyIndex Assembly::addFunctionBased(const models::Joint& j, const std::string& jwhere,
                                                     SimTK::MobilizedBody& parent, const SimTK::Body::Rigid& rigid,
                                                     const JointInfo& info) {
  const int n = static_cast<int>(j.coordinates.size());
  if (n < 1 || n > 6)
    throw ModelError(jwhere + ": a CustomJoint needs 1 to 6 coordinates, got " + std::to_string(n));
  SimTK::Array_<const SimTK::Function*> functions;
  SimTK::Array_<SimTK::Array_<int>> coord_indices;
  SimTK::Array_<SimTK::Vec3> axes;
  const std::array<SimTK::Vec3, 3> rot = independentAxes(j.spatial, 0, jwhere);
  const std::array<SimTK::Vec3, 3> trans = independentAxes(j.spatial, 3, jwhere);
  for (int k = 0; k < 6; ++k) {
    const models::TransformAxis& a = j.spatial[size_t(k)];
    SimTK::Array_<int> idx;
    if (!a.coordinate.empty()) {
      int m = -1;
      for (int c = 0; c < n; ++c)
        if (j.coordinates[size_t(c)].name == a.coordinate) m = c;
      if (m < 0) throw ModelError(jwhere + ": TransformAxis " + std::to_string(k + 1) + " names coordinate '" +
                                  a.coordinate + "' that the joint does not have");
      idx.push_back(m);
    }
    functions.push_back(new FunctionAdapter(a.function, static_cast<int>(idx.size())));  // owned by the mobilizer
    coord_indices.push_back(idx);
    axes.push_back(k < 3 ? rot[size_t(k)] : trans[size_t(k - 3)]);
  }
  SimTK::MobilizedBody::FunctionBased mb(parent, info.X_PF, rigid, info.X_BM, n, functions, coord_indices, axes);
  return mb.getMobilizedBodyIndex();
}

void Assembly::finalize() {
  if (finalized_) return;
  system_.realizeTopology();
  SimTK::State s = system_.getDefaultState();
  // OpenSim (Model::initializeState) gives Ball and Free mobilizers Euler-angle
  // coordinates (one q per coordinate) instead of quaternions.
  matter_.setUseEulerAngles(s, true);
  system_.realizeModel(s);
  for (auto& c : coordinates_) {
    const SimTK::MobilizedBody& mb = matter_.getMobilizedBody(c.mobod);
    c.q_index = mb.getFirstQIndex(s) + c.mobility;
    c.u_index = mb.getFirstUIndex(s) + c.mobility;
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
