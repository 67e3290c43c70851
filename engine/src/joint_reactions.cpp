// Joint reaction loads from Simbody's mobilizer reactions (see joint_reactions.hpp).
#include <sinew/engine/errors.hpp>
#include <sinew/engine/joint_reactions.hpp>

#include <Eigen/Dense>

namespace sinew::engine {

namespace {

// The load (on the child at Mo, in G) of the generalized forces tau applied
// along a multi-mobility joint's speeds (Custom, Ball, Free; Pin and Slider are
// done inline). With H_k = (h_w,k; h_v,k) the mobilizer's hinge-matrix column of
// speed k (V_FM = H u, at Mo, turned into G), the load is F = sum_j a_j B_j with
// B_j = (h_w,j; 0) for a rotational coordinate (a moment along its rotation
// axis) and (0; h_v,j) for a translational one (a force along its direction),
// a from (H^T B) a = tau: F does the mobility forces' power, H^T F = tau. A
// column with no such part (h_w = 0 at this pose) uses the whole H_j; a
// singular system takes the least-squares (minimum-norm) a.
SimTK::SpatialVec mobilityForceLoad(const Engine& engine, const JointInfo& J, const SimTK::MobilizedBody& child,
                                    const SimTK::Rotation& R_GF, const SimTK::State& s) {
  const int n = J.num_coordinates;
  const auto& coords = engine.assembly().coordinates();
  std::vector<SimTK::SpatialVec> H(static_cast<size_t>(n)), B(static_cast<size_t>(n));
  Eigen::VectorXd tau(n);
  for (int k = 0; k < n; ++k) {
    const CoordinateInfo& c = coords[size_t(J.coordinate + k)];
    const SimTK::SpatialVec h = child.getH_FMCol(s, SimTK::MobilizerUIndex(c.mobility));
    H[size_t(k)] = SimTK::SpatialVec(R_GF * h[0], R_GF * h[1]);
    const SimTK::Vec3 zero(0);
    B[size_t(k)] = c.rotational ? SimTK::SpatialVec(H[size_t(k)][0], zero) : SimTK::SpatialVec(zero, H[size_t(k)][1]);
    if ((c.rotational ? B[size_t(k)][0] : B[size_t(k)][1]).normSqr() < 1e-24) B[size_t(k)] = H[size_t(k)];
    tau[k] = engine.mobilityForces()[J.coordinate + k];
  }
  Eigen::MatrixXd A(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      A(i, j) = ~H[size_t(i)][0] * B[size_t(j)][0] + ~H[size_t(i)][1] * B[size_t(j)][1];
  const Eigen::VectorXd a = A.completeOrthogonalDecomposition().solve(tau);
  SimTK::SpatialVec F(SimTK::Vec3(0), SimTK::Vec3(0));
  for (int j = 0; j < n; ++j) F += a[j] * B[size_t(j)];
  return F;
}

// A frame by name, as OpenSim's JointReaction looks it up: "ground", a body, or
// a joint-owned offset frame ("<joint>/<frame>" or the frame's own name when
// unique). Sets rr.frame_body / rr.X_BA; returns the frame's name for labels.
std::string resolveNamedFrame(const Engine& engine, const std::string& name, ResolvedReaction& rr) {
  const Assembly& a = engine.assembly();
  if (name == "ground") return "ground";
  if (a.findBody(name) >= 0) {
    rr.frame_body = a.bodyIndex(name, "express_in_frame");
    return name;
  }
  const size_t slash = name.rfind('/');
  const std::string joint = slash == std::string::npos ? "" : name.substr(0, slash);
  const std::string leaf = slash == std::string::npos ? name : name.substr(slash + 1);
  int found = 0;
  std::string frames;
  for (const JointInfo& J : a.joints()) {
    for (int side = 0; side < 2; ++side) {
      const std::string& fname = side ? J.child_frame_name : J.parent_frame_name;
      if (fname.empty()) continue;
      frames += (frames.empty() ? "" : ", ") + J.name + "/" + fname;
      if (fname != leaf || (!joint.empty() && joint != J.name)) continue;
      if (found++ == 0) {
        rr.frame_body = side ? J.mobod : J.parent_mobod;
        rr.X_BA = side ? J.X_B_offset : J.X_P_offset;
      }
    }
  }
  if (found == 1) return leaf;
  if (found > 1)
    throw InputError("joint reactions: express_in_frame '" + name + "' names " + std::to_string(found) +
                     " joint frames: give it as <joint>/<frame>");
  throw InputError("joint reactions: express_in_frame '" + name +
                   "' is neither ground, child, parent, a body nor a joint frame (joint frames: " + frames + ")");
}

}  // namespace

std::vector<ResolvedReaction> resolveReactions(const Engine& engine, const std::vector<ReactionRequest>& requests) {
  const auto& joints = engine.assembly().joints();
  std::vector<ResolvedReaction> out;
  auto add = [&](int j, const ReactionRequest& r) {
    ResolvedReaction rr;
    rr.joint = j;
    rr.on = r.on;
    rr.in = r.in;
    const JointInfo& J = joints[j];
    const std::string& body = r.on == ReactionBody::Child ? J.child_body : J.parent_body;
    std::string frame = "ground";
    if (r.in == ReactionFrame::Child) {
      rr.frame_body = J.mobod;
      frame = J.child_body;
    } else if (r.in == ReactionFrame::Parent) {
      rr.frame_body = J.parent_mobod;
      frame = J.parent_body;
    } else if (r.in == ReactionFrame::Named) {
      frame = resolveNamedFrame(engine, r.frame, rr);
    }
    rr.label_prefix = J.name + "_on_" + body + "_in_" + frame;
    out.push_back(rr);
  };
  for (const auto& r : requests) {
    if (r.joint == "all") {
      for (size_t j = 0; j < joints.size(); ++j) add(static_cast<int>(j), r);
      continue;
    }
    const int j = engine.assembly().findJoint(r.joint);
    if (j < 0) {
      std::string names;
      for (const auto& J : joints) names += (names.empty() ? "" : ", ") + J.name;
      throw InputError("joint reactions: unknown joint '" + r.joint + "' (model joints: " + names + ")");
    }
    add(j, r);
  }
  return out;
}

std::vector<std::string> reactionLabels(const std::vector<ResolvedReaction>& reactions) {
  static const char* kSuffix[9] = {"_fx", "_fy", "_fz", "_mx", "_my", "_mz", "_px", "_py", "_pz"};
  std::vector<std::string> labels;
  for (const auto& r : reactions)
    for (const char* s : kSuffix) labels.push_back(r.label_prefix + s);
  return labels;
}

void calcJointReactions(Engine& engine, const std::vector<ResolvedReaction>& reactions, Eigen::VectorXd& out) {
  const auto& matter = engine.matter();
  SimTK::State& s = engine.updState();
  engine.system().realize(s, SimTK::Stage::Acceleration);
  SimTK::Vector_<SimTK::SpatialVec> F_M_G;  // on each child at Mo, in G
  matter.calcMobilizerReactionForces(s, F_M_G);
  out.resize(9 * static_cast<Eigen::Index>(reactions.size()));
  const auto& joints = engine.assembly().joints();
  for (size_t k = 0; k < reactions.size(); ++k) {
    const ResolvedReaction& r = reactions[k];
    const JointInfo& J = joints[r.joint];
    const SimTK::MobilizedBody& child = matter.getMobilizedBody(J.mobod);
    const SimTK::MobilizedBody& parent = matter.getMobilizedBody(J.parent_mobod);
    const SimTK::Transform& X_GB = child.getBodyTransform(s);
    const SimTK::Transform& X_GP = parent.getBodyTransform(s);
    SimTK::SpatialVec F = F_M_G[J.mobod];
    // Take out the generalized force applied along the mobility (reserves/residuals):
    // Pin = moment about M's z, Slider = force along M's x, other joints: mobilityForceLoad.
    if (J.coordinate >= 0) {
      const auto type = engine.model().joints[r.joint].type;
      if (type == models::JointType::Pin || type == models::JointType::Slider) {
        const double tau = engine.mobilityForces()[J.coordinate];
        if (tau != 0) {
          const SimTK::Rotation R_GM = X_GB.R() * J.X_BM.R();
          if (type == models::JointType::Pin) F[0] -= tau * SimTK::Vec3(R_GM.z());
          if (type == models::JointType::Slider) F[1] -= tau * SimTK::Vec3(R_GM.x());
        }
      } else if (engine.mobilityForces().segment(J.coordinate, J.num_coordinates).cwiseAbs().maxCoeff() != 0) {
        F -= mobilityForceLoad(engine, J, child, X_GP.R() * J.X_PF.R(), s);
      }
    }
    SimTK::Vec3 p_G = X_GB * J.X_BM.p();  // Mo, the joint centre on the child
    if (r.on == ReactionBody::Parent) {
      // Equal and opposite on the parent, moved to Fo (the joint centre on the parent).
      const SimTK::Vec3 pF_G = X_GP * J.X_PF.p();
      F = -SimTK::shiftForceFromTo(F, p_G, pF_G);
      p_G = pF_G;
    }
    // The frame the result is expressed in (position measured from its origin).
    const SimTK::Transform X_GA = matter.getMobilizedBody(r.frame_body).getBodyTransform(s) * r.X_BA;
    const SimTK::Vec3 f = ~X_GA.R() * F[1];
    const SimTK::Vec3 m = ~X_GA.R() * F[0];
    const SimTK::Vec3 p = ~X_GA * p_G;
    for (int i = 0; i < 3; ++i) {
      out[9 * k + i] = f[i];
      out[9 * k + 3 + i] = m[i];
      out[9 * k + 6 + i] = p[i];
    }
  }
}

}  // namespace sinew::engine
