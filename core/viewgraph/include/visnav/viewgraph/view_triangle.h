#pragma once
// The spherical region spanned by three neighbouring reference views (sec. 6.5): view directions
// (unit vectors from the object's centre; z up, azimuth about z from +x, elevation above the
// x-y plane), barycentric coordinates of a direction in the triangle of three directions, and the
// interpolation between them. Barycentric coordinates are taken in the plane of the three
// directions (gnomonic), so the interpolation of eq. 6.9 is linear in them and holds at the pole.

#include <Eigen/Core>
#include <array>
#include <optional>
#include <vector>

namespace visnav::viewgraph {

struct Viewpoint {
  double azimuthDeg = 0.0;  ///< (-180, 180]
  double elevationDeg = 0.0;
  double radius = 0.0;  ///< m
};

Eigen::Vector3d viewDirection(double azimuthDeg, double elevationDeg);
/// Azimuth and elevation of a direction (any length > 0), radius left 0.
Viewpoint viewpointOf(const Eigen::Vector3d& direction);
/// Azimuth difference a - b wrapped to (-180, 180].
double azimuthDifferenceDeg(double a, double b);

using ViewTriangle = std::array<Eigen::Vector3d, 3>;

/// lambda with lambda_1 + lambda_2 + lambda_3 = 1 and the ray of `direction` through
/// sum_j lambda_j t_j. nullopt for a degenerate triangle or a direction parallel to its plane.
std::optional<Eigen::Vector3d> barycentric(const ViewTriangle& t, const Eigen::Vector3d& direction);
/// The unit direction of sum_j lambda_j t_j.
Eigen::Vector3d interpolateDirection(const ViewTriangle& t, const Eigen::Vector3d& lambda);
/// The standard error (deg of arc) of interpolateDirection(t, lambda) when (lambda_2, lambda_3)
/// has `covariance` (lambda_1 = 1 - both): sqrt(trace(J C J^T)), J its derivative.
double interpolatedDirectionStdErrorDeg(const ViewTriangle& t, const Eigen::Vector3d& lambda,
                                        const Eigen::Matrix2d& covariance);
/// Inside the spanned region: every lambda_j >= -tolerance.
bool insideTriangle(const Eigen::Vector3d& lambda, double tolerance = 0.0);
/// The nearest lambda inside the region (the closest point of the planar triangle, in lambda).
Eigen::Vector3d clampToTriangle(const Eigen::Vector3d& lambda);
/// The smallest interior angle (degrees) of the planar triangle of the three directions.
double smallestAngleDeg(const ViewTriangle& t);

/// The triangle of three of `directions` that encloses `direction`: among the `candidates`
/// directions nearest to it, the enclosing triple with the smallest perimeter whose smallest
/// angle is at least minAngleDeg. Indices into `directions`; nullopt when none encloses it.
std::optional<std::array<int, 3>> enclosingTriangle(const std::vector<Eigen::Vector3d>& directions,
                                                    const Eigen::Vector3d& direction,
                                                    int candidates = 8, double minAngleDeg = 15.0);

}  // namespace visnav::viewgraph
