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
// separately by the caller.
#pragma once

#include <sinew/engine/engine.hpp>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace sinew::engine {

enum class ReactionBody { Child, Parent };
enum class ReactionFrame { Ground, Child, Parent };

struct ReactionRequest {
  std::string joint;
  ReactionBody on = ReactionBody::Child;
  ReactionFrame in = ReactionFrame::Ground;
};

/// A request resolved against an Engine (indices and names checked).
struct ResolvedReaction {
  int joint = -1;  ///< into Assembly::joints()
  ReactionBody on = ReactionBody::Child;
  ReactionFrame in = ReactionFrame::Ground;
  std::string label_prefix;  ///< "<joint>_on_<body>_in_<frame>"
};

/// Checks names; "all" (single request) expands to every joint in tree order
/// with the request's on/in. Throws InputError naming the unknown joint.
std::vector<ResolvedReaction> resolveReactions(const Engine& engine, const std::vector<ReactionRequest>& requests);

/// OpenSim column labels: prefix + _fx _fy _fz _mx _my _mz _px _py _pz (9 per reaction).
std::vector<std::string> reactionLabels(const std::vector<ResolvedReaction>& reactions);

/// Fills out (9 per reaction: force [N], moment [N·m] about the joint centre,
/// joint-centre position [m], all in the reaction's frame). Realizes Acceleration.
void calcJointReactions(Engine& engine, const std::vector<ResolvedReaction>& reactions, Eigen::VectorXd& out);

}  // namespace sinew::engine
