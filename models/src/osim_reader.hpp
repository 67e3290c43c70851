// Private interface between the .osim reader's parts: bodies and joints
// (osim_bodies.cpp), wrap objects (osim_wrap.cpp), forces and muscles
// (osim_forces.cpp), document level (osim_model.cpp).
#pragma once

#include <pugixml.hpp>

#include <string>

#include "osim_xml.hpp"
#include "sinew/models/model.hpp"

namespace sinew::models::detail {

// Unit-length tolerance for joint axes (arm26's axes are unit to ~5e-9).
constexpr double kAxisUnitTolerance = 1e-6;
// A Pin/Slider axis off unit length by at most this is normalised with a
// warning (leg6dof9musc-family ankle_r: 1.3e-4); farther off is an error.
constexpr double kAxisNormaliseTolerance = 1e-3;

// Reads <Ground>, <BodySet> (with each body's WrapObjectSet) and the joints
// (4.0 <JointSet>, or pre-4.0 joints nested in each body). Fills
// model.ground_name, bodies, wrap_objects, joints (file order; tree order is
// established by the caller). The 4.0 layout is recognised by <Ground> or
// <JointSet>, not by the version number.
void readBodiesAndJoints(XmlContext& ctx, const pugi::xml_node& model_el, Model& model);

// Reads one body's <WrapObjectSet> into model.wrap_objects.
void readWrapObjectSet(XmlContext& ctx, const pugi::xml_node& set, const std::string& body, Model& model);

// Reads <ForceSet>: muscles and CoordinateActuators; other forces are warned
// about. Needs bodies, wrap objects and joints already read.
void readForceSet(XmlContext& ctx, const pugi::xml_node& force_set, Model& model);

// Reads <ConstraintSet> (CoordinateCouplerConstraint) into model.couplers.
// Needs the joints (coordinates) already read.
void readConstraintSet(XmlContext& ctx, const pugi::xml_node& set, Model& model);

// An actuator's optimal_force (> 0, default 1), min/max_control (default
// unbounded; "infinity" = ±kUnbounded; max >= min) and appliesForce /
// isDisabled; `fail` at `el` on bad values. Shared by every actuator type.
void readActuatorControls(const XmlContext& ctx, const pugi::xml_node& el, double& optimal_force, double& min_control,
                          double& max_control, bool& applies_force);

// One <CoordinateActuator>; `model` (may be null) validates the coordinate.
CoordinateActuator readCoordinateActuator(XmlContext& ctx, const pugi::xml_node& el, const Model* model);

// Resolves a frame reference naming a body: "/bodyset/r_humerus", "/ground",
// "r_humerus", "../r_humerus" (4.0 socket paths) or a plain body name (old
// <body>). Fails at `el` with the list of known bodies otherwise.
std::string resolveBody(const XmlContext& ctx, const pugi::xml_node& el, const std::string& ref, const Model& model);

// True if `name` is the ground or one of the model's bodies.
bool isBodyOrGround(const Model& model, const std::string& name);

// |a| within kAxisUnitTolerance of 1: unchanged. Within kAxisNormaliseTolerance:
// normalised, with a warning naming `joint` and |a|. Otherwise fails at `el`.
void normaliseNearUnitAxis(XmlContext& ctx, const pugi::xml_node& el, Vec3& a, const std::string& joint);

// Fails at `el` unless every element is finite and >= 0 (or > 0 if strict).
void requireNonNegative(const XmlContext& ctx, const pugi::xml_node& el, double v, bool strictly_positive,
                        const std::string& what);

}  // namespace sinew::models::detail
