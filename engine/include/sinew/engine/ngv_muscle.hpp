// Engine-free NGV muscle descriptions from an .osim model (for `--method ngv`
// calibration): the kinematic tree, path points and wrap obstacles of one muscle
// as a sinew::wrapping::MuscleDescription, with the engine's wrap assignment rule
// (OpenSim range, else the segment the obstacle intersects or lies nearest to at
// the default pose; see muscle_path.hpp). The result needs no Simbody to evaluate:
// MuscleSensitivityEvaluator (wrapping/muscle_sensitivity.hpp) gives the moment
// arms and their exact derivatives with respect to points, obstacle poses and sizes.
#pragma once

#include <sinew/models/model.hpp>
#include <sinew/wrapping/muscle_sensitivity.hpp>

#include <string>
#include <vector>

namespace sinew::engine {

/// Description of muscle `muscle` of `model`. q of the result is ordered as
/// model.coordinates() (tree order, = Engine::coordinateNames()), written to
/// coordinate_names if given. Inactive wrap objects are left out (as the engine).
/// Throws ModelError naming the file, muscle, body or wrap object on bad input.
wrapping::MuscleDescription describeNgvMuscle(const models::Model& model, const std::string& muscle,
                                              std::vector<std::string>* coordinate_names = nullptr);

/// The same description with its parameters written back into the model (path
/// point locations, wrap object translations, xyz_body_rotation, radius /
/// dimensions / torus radii), e.g. to save a calibrated .osim. Wrap objects shared
/// by several muscles take the values of this description.
void applyNgvMuscle(const wrapping::MuscleDescription& d, const std::string& muscle, models::Model& model);

}  // namespace sinew::engine
