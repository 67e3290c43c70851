// Internals shared by the viewer's sources.
#pragma once

#include <sinew/engine/muscle_path.hpp>
#include <sinew/viewer/view.hpp>

namespace sinew::viewer {

/// One solved muscle path as drawn: the station polyline with each geodesic
/// replaced by its samples (wrapping::samplePath), straight and geodesic lengths.
MuscleFrame musclePathFrame(const engine::MusclePathState& ps);

/// A scene run's paths.json as view data (no Simbody).
ViewData sceneViewData(const ResultFolder& folder);

/// The page template (three.js and the data are spliced in by renderPage).
extern const char* const kPageTemplate;

}  // namespace sinew::viewer
