// `sinew view`: any result folder as one self-contained offline HTML page drawn
// with three.js (inlined from Debian's libjs-three): the skeleton, the muscles as
// their NGV paths (straight segments + geodesic samples on the wrap surfaces)
// coloured by activation or force, the wrap surfaces, the joint reaction forces
// as arrows, animated over the result's frames.
//
// Result folders it opens (detected from their files, see openResultFolder):
//   - `sinew id`            summary.json + inverse_dynamics.sto (+ SO, JointReaction .sto)
//   - a `sinew batch` trial summary.json with "trial" + the same tables
//   - `sinew simulate --model`  summary.json ("kind": "model") + states.sto
//   - `sinew simulate SCENE`    paths.json (format sinew-simulate-paths-1)
// For the first three the model is rebuilt (engine::Engine) and every frame's
// body poses and muscle paths are recomputed from q: the id folders' q comes
// from the motion through the same OpenSim preprocessing `sinew id` used
// (engine::CoordinateTrajectories with the summary's low-pass and degrees
// flag) at the time stamps of inverse_dynamics.sto; the simulate folder's q
// from states.sto.
//
// Frames and units: positions [m] in ground G; a pose is R_GB (row-major 3x3)
// followed by p_GB, 12 numbers.
#pragma once

#include <sinew/error.hpp>

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace sinew::viewer {

/// Not a result folder, a file it names missing or malformed, three.js not
/// installed. The message names the folder or file and what was expected.
class ViewerError : public Error {
 public:
  using Error::Error;
};

using Point = std::array<double, 3>;
using Pose = std::array<double, 12>;  ///< R_GB row-major, then p_GB [m]

enum class ResultKind { Id, BatchTrial, SimulateModel, SimulateScene };
const char* toString(ResultKind k);

/// What openResultFolder found: the kind and the files it needs (resolved).
struct ResultFolder {
  ResultKind kind = ResultKind::Id;
  std::string dir;
  nlohmann::json summary;       ///< summary.json (paths.json for a scene)
  std::string model_file;       ///< resolved .osim (not for a scene)
  std::string motion_file;      ///< resolved motion (id, batch trial)
  std::string states_file;      ///< states.sto (simulate --model)
};

/// Overrides for files a summary names by a path relative to where the run was
/// started (empty: resolve as described at openResultFolder).
struct ViewOptions {
  std::string model_file, motion_file;
};

/// Detects the kind of `dir` (a folder, or a scene run's paths.json) and resolves
/// the model and motion files: a path in summary.json is used as written when it
/// exists (absolute, or relative to the current directory), else relative to the
/// folder and its parent folders, else under the bundled data folder when it
/// starts with "data/". Throws ViewerError naming the folder or file.
ResultFolder openResultFolder(const std::string& dir, const ViewOptions& options = {});

/// A simple solid in a body frame: a capsule from a to b, or a sphere at a.
struct Solid {
  std::string type = "capsule";  ///< "capsule" | "sphere"
  Point a{0, 0, 0}, b{0, 0, 0};
  double radius = 0;             ///< [m]
};

struct ViewBody {
  std::string name;
  std::vector<Solid> solids;  ///< from the joint centres (OpenSim geometry files are not read)
};

/// A wrap surface on a body: shape and parameters as in paths.json.
struct ViewSurface {
  std::string name, body, shape;  ///< shape: cylinder, sphere, ellipsoid, torus, ...
  Pose X_BS{};                    ///< surface frame S in the body frame (R row-major, p)
  nlohmann::json params;          ///< radius / radii / length / major_radius ...
};

/// One muscle (or cable) in one frame.
struct MuscleFrame {
  std::vector<std::vector<Point>> lines;      ///< polylines in G, geodesic samples included
  std::vector<std::vector<Point>> geodesics;  ///< the parts on wrap surfaces, in G
  double straight_length = 0;  ///< [m] sum of the straight segments
  double geodesic_length = 0;  ///< [m] sum of the geodesics (exact, from the solver)
  double value = 0;            ///< activation [-] (or a scene cable's tension [N])
  double force = 0;            ///< muscle force [N] (static optimization), 0 when unknown
};

struct ReactionFrame {
  Point point{0, 0, 0}, force{0, 0, 0};  ///< [m], [N] in G
};

struct ViewFrame {
  double time = 0;                     ///< [s]
  std::vector<Pose> bodies;            ///< per ViewData::bodies
  std::vector<MuscleFrame> muscles;    ///< per ViewData::muscles
  std::vector<ReactionFrame> reactions;///< per ViewData::reactions
};

/// Everything the page draws.
struct ViewData {
  ResultKind kind = ResultKind::Id;
  std::string title;
  Point gravity{0, -9.80665, 0};
  std::vector<ViewBody> bodies;        ///< ground excluded
  std::vector<ViewSurface> surfaces;
  std::vector<std::string> muscles;
  std::vector<std::string> reactions;  ///< reaction labels drawn (expressed in ground)
  std::string colour_by = "none";      ///< "activation" | "force" | "tension" | "none"
  double colour_max = 1;               ///< value mapped to the top of the colour scale
  double force_max = 0;                ///< [N] largest |force| over all frames (0: no forces)
  std::vector<ViewFrame> frames;
  std::vector<std::string> notes;      ///< shown on the page (what was not drawn and why)
};

/// Recomputes the frames of an id / batch-trial / simulate-model folder, or
/// converts a scene run's paths.json. Throws ViewerError (and the engine's
/// errors, which name the model or motion file) on bad input.
ViewData extractViewData(const ResultFolder& folder);

/// The page data as JSON (coordinates rounded to 1e-7 m).
nlohmann::json toJson(const ViewData& data);

/// The whole page with three.js inlined. Throws ViewerError when three.js is
/// not found (scripts/install-deps.sh installs libjs-three).
std::string renderPage(const ViewData& data);

/// openResultFolder + extractViewData + renderPage, written atomically to `out`
/// (default DIR/view.html). Returns the path written.
std::string writeViewPage(const std::string& dir, const std::string& out, const ViewOptions& options,
                          ViewData* data = nullptr);

}  // namespace sinew::viewer
