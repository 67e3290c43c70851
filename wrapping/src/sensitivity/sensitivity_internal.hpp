// Private: explicit (geodesic coordinates held fixed) variations of a path's
// points and boundary trihedra with respect to one parameter (sensitivity*.cpp).
#pragma once

#include <sinew/wrapping/errors.hpp>
#include <sinew/wrapping/ngv.hpp>
#include <sinew/wrapping/sensitivity.hpp>

#include <Eigen/Core>

namespace sinew::wrapping::detail {

/// Explicit variation of one active geodesic's boundary trihedra per unit theta,
/// in G, with the geodesic's coordinates fixed (Sec. 2 of docs/wrapping_sensitivity.md).
struct TrihedronVariation {
  Eigen::Vector3d xP = Eigen::Vector3d::Zero(), NP = Eigen::Vector3d::Zero(), BP = Eigen::Vector3d::Zero();
  Eigen::Vector3d xQ = Eigen::Vector3d::Zero(), NQ = Eigen::Vector3d::Zero(), BQ = Eigen::Vector3d::Zero();
  double dlength = 0;  ///< change of the geodesic length at fixed coordinates
};

/// Rigid variation of an obstacle's frame: translation dp and rotation dphi (about
/// the S origin o_G), applied to a geodesic state in G.
void rigidVariation(const ngv::GeodesicState& g, const Eigen::Vector3d& o_G, const Eigen::Vector3d& dp_G,
                    const Eigen::Vector3d& dphi_G, TrihedronVariation& out);

/// Radius variation of a sphere or cylinder obstacle (throws WrappingError
/// for other surface types, naming `who`).
void radiusVariation(const Obstacle& o, const ngv::GeodesicState& g, const std::string& who,
                     TrihedronVariation& out);

/// Size `index` variation of an ellipsoid (0..2 semi-axes) or torus (0 major, 1
/// minor radius): central difference of two shoots at fixed chart coordinates
/// (sensitivity_shape.cpp). Sphere / cylinder index 0 delegates to radiusVariation.
/// Throws WrappingError (naming `who`) for other shapes or indices.
void dimensionVariation(const Obstacle& o, const GeodesicParams& g_S, const ngv::GeodesicState& g, int index,
                        const std::string& who, TrihedronVariation& out);

/// Throws WrappingError unless dimensionVariation supports (surface, index).
void checkDimensionSupported(const Surface& s, int index, const std::string& who);

}  // namespace sinew::wrapping::detail
