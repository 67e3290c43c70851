// Joint reaction loads (OpenSim JointReaction semantics) from Simbody's
// mobilizer reaction forces.
//
// The Engine's state must hold q, u and the applied loads (muscle tensions,
// mobility forces) whose forward dynamics reproduce the wanted accelerations;
// calcJointReactions() realizes Acceleration and calls
// SimbodyMatterSubsystem::calcMobilizerReactionForces (load on the child at the
// origin Mo of the mobilizer frame M = the child's joint frame, in G).
//
// What is reported: the load the joint (its constraint) transmits, on the chosen
// body, at the joint centre, expressed in the chosen frame. Generalized forces
// applied along a coordinate (reserve / residual actuators, Engine mobility
// forces) are NOT folded in: Simbody's mobilizer reaction contains them (the
// mobilizer transmits them), so their load is subtracted and they are reported
// separately by the caller. That load is a moment about the axis (Pin), a force
// along it (Slider), and for Custom / Ball / Free joints moments along the
// rotational coordinates' axes and forces along the translational ones whose
// power is the mobility forces' (joint_reactions.cpp: mobilityForceLoad).
// OpenSim's JointReaction reports Simbody's reaction as it is (Joint::
// calcReactionOnChildExpressedInGround), i.e. with those mobility forces in it.
#pragma once

#include <sinew/engine/engine.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sinew::engine {

enum class ReactionBody { Child, Parent };
/// OpenSim JointReaction `express_in_frame`: `ground`; the keywords `child` /
/// `parent`, which mean the *base body* of the joint's child / parent frame
/// (OpenSim: joint.getChildFrame().findBaseFrame()); or `Named`: a body name
/// or a joint-owned offset frame ("pin1/rod1_offset" or "rod1_offset").
enum class ReactionFrame { Ground, Child, Parent, Named };

struct ReactionRequest {
  std::string joint;
  ReactionBody on = ReactionBody::Child;
  ReactionFrame in = ReactionFrame::Ground;
  std::string frame{};  ///< for ReactionFrame::Named
};

/// A request resolved against an Engine (indices and names checked).
struct ResolvedReaction {
  int joint = -1;  ///< into Assembly::joints()
  ReactionBody on = ReactionBody::Child;
  ReactionFrame in = ReactionFrame::Ground;
  SimTK::MobilizedBodyIndex frame_body{0};  ///< body the expressing frame is fixed to (0 = ground)
  SimTK::Transform X_BA;                    ///< the expressing frame A in that body
  std::string label_prefix;  ///< "<joint>_on_<body>_in_<frame>" (frame: ground, a body or an offset frame's name)
};

/// Checks names; "all" (single request) expands to every joint in tree order
/// with the request's on/in. Throws InputError naming the unknown joint or frame.
std::vector<ResolvedReaction> resolveReactions(const Engine& engine, const std::vector<ReactionRequest>& requests);

/// OpenSim column labels: prefix + _fx _fy _fz _mx _my _mz _px _py _pz (9 per reaction).
std::vector<std::string> reactionLabels(const std::vector<ResolvedReaction>& reactions);

/// Fills out (9 per reaction: force [N], moment [N·m] about the joint centre,
/// joint-centre position [m] measured from the expressing frame's origin, all in
/// that frame). Realizes Acceleration.
void calcJointReactions(Engine& engine, const std::vector<ResolvedReaction>& reactions, Eigen::VectorXd& out);

}  // namespace sinew::engine
