#pragma once
// Feature triangles of sec. 6.5 (fig. 6.14): matched features grouped into approximately
// equilateral triangles, each characterised by its interior angles alpha_ia, beta_ia, gamma_ia.
// The angles are invariant to the image's rotation and scale, and vary with the viewpoint.

#include <Eigen/Core>
#include <array>
#include <opencv2/core/types.hpp>
#include <vector>

namespace visnav::viewgraph {

/// The interior angles (degrees) at a, b and c of the triangle abc; they sum to 180. A degenerate
/// triangle (two corners coincide) gives NaN.
Eigen::Vector3d interiorAngles(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c);

/// The summed variance (deg^2) of the three interior angles of abc when every corner moves by
/// isotropic image noise of 1 px standard deviation, to first order. The angle at a, between
/// sides c = |ab| and b = |ac| opposite side a = |bc|, has variance 1/b^2 + 1/c^2 + a^2/(b^2 c^2)
/// (rad^2): the far corners move it across its sides, its own corner across both. Small
/// triangles have noisy angles. NaN for a degenerate triangle.
double interiorAngleVariance(const cv::Point2f& a, const cv::Point2f& b, const cv::Point2f& c);

struct TriangleSettings {
  /// The points' bounding box is cut into square cells, n along its longer side, for each n in
  /// gridCells (triangles of several sizes); the point nearest each cell's centre represents it.
  std::vector<int> gridCells{3, 4, 5, 6, 7, 8};
  double minAngleDeg = 30.0;  ///< every interior angle in [min, max] (approximately equilateral)
  double maxAngleDeg = 90.0;
  int maxTriangles = 400;  ///< the first ones, grid by grid in row-major cell order
};

/// Triangles over `points` (indices into it): per grid, each 2 x 2 block of cells with
/// representatives gives two triangles, split along its shorter diagonal (the Delaunay choice for
/// four points); a block missing one corner gives the one triangle of the other three. Only
/// triangles whose angles all lie in the settings' range are kept. Deterministic in the points'
/// order.
std::vector<std::array<int, 3>> equilateralTriangles(const std::vector<cv::Point2f>& points,
                                                     const TriangleSettings& settings = {});

}  // namespace visnav::viewgraph
