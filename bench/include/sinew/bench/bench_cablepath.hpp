// Simbody 3.7's own cable wrapping (CablePath, from Debian's libsimbody-dev) on a
// bench scene, for the side-by-side comparison of `sinew bench wrapping`. Simbody
// stays behind this header (pimpl).
#pragma once

#include <sinew/bench/bench_wrapping_scenes.hpp>

#include <memory>

namespace sinew::bench {

/// One Simbody CablePath from origin to insertion (both fixed in Ground) over the
/// scene's cylinders, each a CableObstacle::Surface (ContactGeometry::Cylinder) on
/// its own MobilizedBody::Free whose pose is prescribed per step (set q, realize
/// Position). CablePath warm-starts from its previous contact points (they persist
/// in the State's cache); the first solve starts from contact-point hints computed
/// with the planar belt oracle, so `initial` must have all cylinders parallel to z.
class CablePathBench {
 public:
  explicit CablePathBench(const SceneState& initial);
  ~CablePathBench();
  CablePathBench(const CablePathBench&) = delete;
  CablePathBench& operator=(const CablePathBench&) = delete;

  /// Place the cylinders as in `s` and re-solve the path (realize Position, which
  /// runs CablePath's Newton solve). Returns the cable length [m].
  double solve(const SceneState& s);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sinew::bench
