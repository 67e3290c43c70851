// Forward kinematics of a model tree (see chain.hpp).
#include <sinew/calibration/errors.hpp>
#include <sinew/calibration/chain.hpp>

#include <stdexcept>

namespace sinew::calibration {

namespace {
Eigen::Vector3d toE(const models::Vec3& v) { return {v[0], v[1], v[2]}; }
Eigen::Isometry3d offset(const models::OffsetFrame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = bodyFixedXYZ(toE(f.orientation));
  X.translation() = toE(f.translation);
  return X;
}
}  // namespace

Eigen::Matrix3d bodyFixedXYZ(const Eigen::Vector3d& a) {
  return (Eigen::AngleAxisd(a[0], Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(a[1], Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(a[2], Eigen::Vector3d::UnitZ()))
      .toRotationMatrix();
}

Chain::Chain(const models::Model& model) {
  const std::string where = model.source_file.empty() ? "model '" + model.name + "'" : model.source_file;
  body_names_.push_back(model.ground_name);
  for (const auto& b : model.bodies) body_names_.push_back(b.name);
  for (const auto& j : model.joints) {
    JointRec r;
    r.parent = bodyIndex(j.parent_frame.body);
    r.child = bodyIndex(j.child_frame.body);
    if (r.parent < 0 || r.child <= 0)
      throw CalibrationError(where + ": joint '" + j.name + "': unknown parent '" + j.parent_frame.body +
                                  "' or child '" + j.child_frame.body + "' body");
    if (j.type == models::JointType::Custom || j.type == models::JointType::Ball || j.type == models::JointType::Free)
      throw CalibrationError(where + ": joint '" + j.name + "' (" + models::jointTypeName(j.type) +
                             "): calibration supports Weld, Pin and Slider joints (and CustomJoints equivalent to "
                             "them), not a CustomJoint with several or non-identity TransformAxes, a Ball or a Free joint");
    r.X_PF = offset(j.parent_frame);
    r.X_CM = offset(j.child_frame);
    r.axis_F = toE(j.axis).normalized();
    r.slider = j.type == models::JointType::Slider;
    if (j.type != models::JointType::Weld && j.coordinate) {
      r.coord = static_cast<int>(coord_names_.size());
      coord_names_.push_back(j.coordinate->name);
      slider_.push_back(r.slider ? 1 : 0);
      coord_parent_.push_back(r.parent);
      default_q_.push_back(j.coordinate->default_value);
      ranges_.push_back({j.coordinate->range_min, j.coordinate->range_max});
    }
    joints_.push_back(r);
  }
  const int nb = numBodies(), nc = numCoordinates();
  depends_.assign(nb, std::vector<char>(nc, 0));
  std::vector<char> placed(nb, 0);
  placed[0] = 1;
  for (const auto& r : joints_) {
    if (!placed[r.parent])
      throw CalibrationError(where + ": joint of body '" + body_names_[r.child] +
                                  "': parent body '" + body_names_[r.parent] + "' is not placed before it");
    depends_[r.child] = depends_[r.parent];
    if (r.coord >= 0) depends_[r.child][r.coord] = 1;
    placed[r.child] = 1;
  }
}

int Chain::bodyIndex(const std::string& name) const {
  for (size_t i = 0; i < body_names_.size(); ++i)
    if (body_names_[i] == name) return static_cast<int>(i);
  return -1;
}

int Chain::coordinateIndex(const std::string& name) const {
  for (size_t i = 0; i < coord_names_.size(); ++i)
    if (coord_names_[i] == name) return static_cast<int>(i);
  return -1;
}

Eigen::VectorXd Chain::defaultQ() const {
  return Eigen::Map<const Eigen::VectorXd>(default_q_.data(), static_cast<Eigen::Index>(default_q_.size()));
}

std::vector<int> Chain::coordinatesBetween(int a, int b) const {
  std::vector<int> out;
  for (int c = 0; c < numCoordinates(); ++c)
    if (depends_[a][c] != depends_[b][c]) out.push_back(c);
  return out;
}

ChainPose Chain::calcPose(const Eigen::VectorXd& q) const {
  if (q.size() != numCoordinates())
    throw CalibrationError("Chain::calcPose: expected " + std::to_string(numCoordinates()) +
                                " coordinates, got " + std::to_string(q.size()));
  ChainPose pose;
  const int nb = numBodies(), nc = numCoordinates();
  std::vector<Eigen::Isometry3d> X(nb, Eigen::Isometry3d::Identity());
  pose.axis_G.assign(nc, Eigen::Vector3d::Zero());
  pose.origin_G.assign(nc, Eigen::Vector3d::Zero());
  for (const auto& r : joints_) {
    const Eigen::Isometry3d X_GF = X[r.parent] * r.X_PF;
    Eigen::Isometry3d X_FM = Eigen::Isometry3d::Identity();
    if (r.coord >= 0) {
      const double qc = q[r.coord];
      if (r.slider)
        X_FM.translation() = r.axis_F * qc;
      else
        X_FM.linear() = Eigen::AngleAxisd(qc, r.axis_F).toRotationMatrix();
      pose.axis_G[r.coord] = X_GF.linear() * r.axis_F;
      pose.origin_G[r.coord] = X_GF.translation();
    }
    X[r.child] = X_GF * X_FM * r.X_CM.inverse();
  }
  pose.R_GB.resize(nb);
  pose.p_GB.resize(nb);
  for (int b = 0; b < nb; ++b) {
    pose.R_GB[b] = X[b].linear();
    pose.p_GB[b] = X[b].translation();
  }
  return pose;
}

}  // namespace sinew::calibration
