// Path parameter structures per muscle (Chen2025 §II-A): a path is a chain of
// segments, each straight (p_straight: anchors P, S), single-cylinder
// (p_single: + R, u_C, alpha, beta) or double-cylinder (p_double); anchors shared
// by consecutive segments are via points.
//
// Parameter vector p (optimizer units: mm and rad, the paper's units):
//   anchor:   x, y, z [mm] in the anchor's body frame
//   cylinder: R [mm], c_x, c_y, c_z [mm] (centre in the cylinder's body frame),
//             alpha, beta [rad]: axis z_C = Rx(alpha) Ry(beta) e_z in the body
//             frame (body-fixed X-Y-Z with the third angle 0, which a cylinder
//             does not see). The obstacle-set wrap goes counter-clockwise about z_C.
#pragma once

#include <sinew/calibration/chain.hpp>
#include <sinew/models/model.hpp>

#include <Eigen/Core>

#include <map>
#include <set>
#include <string>
#include <vector>

namespace sinew::calibration {

/// --structure: as in the model (via points, cylinders; an ellipsoid or sphere is
/// replaced by a cylinder), "modified" (origin, insertion and one cylinder per
/// crossed joint, no via points, Chen2025 §II-C second scenario), or one / two
/// cylinders for every muscle.
enum class StructureKind { Original, Modified, SingleCylinder, DoubleCylinder };
StructureKind parseStructureKind(const std::string& s);  ///< throws CalibrationError
const char* toString(StructureKind k);

struct AnchorDef {
  std::string name;       ///< e.g. "TRIlat-P4"
  int body = 0;           ///< chain body index
  int model_point = -1;   ///< index into the muscle's models::PathPoint list
  bool bounded = false;   ///< origin / insertion: +-30 mm of the initial value (Chen2025 §II-C)
  int param = 0;          ///< offset of x, y, z in p
};

struct CylinderDef {
  std::string name;       ///< written as the WrapCylinder name
  int body = 0;
  int param = 0;          ///< offset of R, c (3), alpha, beta in p
  std::string source;     ///< model wrap object it came from (original structure), else empty
  int segment_first_point = 0;  ///< 1-based OpenSim PathWrap range start (range = first, first + 1)
};

struct SegmentDef {
  int anchor_a = 0, anchor_b = 0;   ///< into MusclePath::anchors
  std::vector<int> cylinders;       ///< 0, 1 or 2, ordered origin -> insertion
};

struct MusclePath {
  std::string muscle;
  StructureKind kind = StructureKind::Original;
  std::vector<AnchorDef> anchors;
  std::vector<CylinderDef> cylinders;
  std::vector<SegmentDef> segments;
  std::vector<int> coordinates;     ///< chain coordinates the muscle crosses (moment arms fitted)
  int dim = 0;
  std::vector<std::string> param_names;
  Eigen::VectorXd p_initial;        ///< centre of the random initialization (model values)
  std::vector<double> lower, upper; ///< bounds (+-inf when free)
  /// Model-derived reference parameters (original structure) when available.
  bool has_reference = false;
  Eigen::VectorXd p_reference;
  std::vector<std::string> notes;   ///< what was approximated or fixed, for the report
  /// Wrap objects of the model's path left out (buildMusclePath's
  /// idle_wrap_objects): the written path drops their PathWraps, since the
  /// calibrated path was fitted without them.
  std::vector<std::string> idle_wrap_objects;
};

/// Builds the structure of one muscle. `segment_of_wrap` maps a PathWrap name to
/// the 0-based path segment it sits on (the engine's assignment); missing
/// entries use the PathWrap range, else the segment nearest to the wrap object
/// origin at the default pose. Throws CalibrationError naming the muscle on
/// unsupported input (more than two obstacles on one segment, unknown body).
/// `idle_wrap_objects` (original structure): wrap objects the model's own path
/// never touches at the calibration configurations. They are left out of p (no
/// moment-arm target can identify their parameters); the written model keeps
/// the wrap objects but drops them from this muscle's path, because a
/// calibrated path may touch them where the model's did not (measured on arm26:
/// TRIlong over TRIlonghh at shoulder 40-85 deg, up to 7 mm of moment arm); each
/// one gets a note.
MusclePath buildMusclePath(const models::Model& model, const Chain& chain, const std::string& muscle,
                           StructureKind kind, const std::map<std::string, int>& segment_of_wrap = {},
                           const std::set<std::string>& idle_wrap_objects = {});

/// Cylinder axis z_C in its body frame from (alpha, beta).
Eigen::Vector3d cylinderAxis(double alpha, double beta);

/// Separable parameter blocks: J(p) = sum_b J_b(p_b), J_b over the moment arms
/// `columns` (indices into MusclePath::coordinates), which depend on the
/// parameters `params` only. A segment's length changes with a coordinate only if
/// the coordinate lies between its end bodies or an end body and its cylinders'
/// body, so the moment arm (Chen2025 Eq. 3, sum over segments) is a sum over
/// those segments; segments sharing an anchor or a coordinate are one block.
/// E.g. TRIlong (original structure, TRIlonghh idle): shoulder = base-humerus
/// segment, elbow = humerus-ulna segment, 2 blocks. Blocks ordered by their first
/// parameter, params and columns ascending.
struct SeparableBlock {
  std::vector<int> params;
  std::vector<int> columns;
};
std::vector<SeparableBlock> separableBlocks(const MusclePath& mp, const Chain& chain);

}  // namespace sinew::calibration
