#pragma once
// Control criteria of a view (sec. 6.2.1): how many features there are and how they are spread
// over the image. One implementation serves teach mode (waypoint quality, issue 6) and the
// reference-view selection of Global servoing (issue 8).
//
//   number of correspondences  C(I) = n, normalised C_n(I)          eq. 6.2
//   entropies E_u, E_v over N = 10 columns / rows                   eq. 6.3, 6.4
//   centroid deviation |ū|, |v̄| from the principal point            eq. 6.5 (see below)
//   variances σ_u, σ_v of the positions                              eq. 6.6
//
// Conventions and normalisation (deviations from the printed equations: docs/thesis-errata.md):
// - positions are pixels with the origin at the centre of the top-left pixel (docs/frames.md),
//   so the image spans [-0.5, width - 0.5] x [-0.5, height - 0.5]; column i of N covers
//   [i, i+1) * width / N of that span. A position outside the image counts in the nearest
//   border column / row.
// - E_u, E_v use log base N, so they lie in [0, 1]: 1 = the same number of features in every
//   column (row), 0 = all in one. An empty set has entropy 0.
// - centroid deviation: |mean(u) - u0| (the text's "deviation of the feature centroid from the
//   origin"); the printed formula, mean(|u_i - u0|), is kept as meanAbsoluteOffset for
//   comparison (docs/thesis-errata.md). Normalised by half the image size: 0 = centred,
//   1 = on the border.
// - spread: σ_u / (width² / 12), the variance relative to that of positions spread uniformly
//   over the image width; about 1 for a uniform spread, 0 for a single column, up to 3 for
//   features on the two borders only.

#include <cstddef>
#include <vector>

#include "visnav/vision/augmented_feature.h"
#include "visnav/vision/matcher.h"

namespace visnav::vision {

/// The image the criteria refer to: its size and principal point (u0, v0), pixels.
struct CriteriaImage {
  int width = 0;
  int height = 0;
  double u0 = 0.0;
  double v0 = 0.0;
  /// Principal point at the image centre.
  static CriteriaImage centred(int width, int height) {
    return {width, height, 0.5 * (width - 1), 0.5 * (height - 1)};
  }
};

/// Criteria of one set of image positions (a view's features, or the matched ones).
struct ViewCriteria {
  std::size_t count = 0;
  double entropyU = 0.0;            ///< eq. 6.3, [0, 1]
  double entropyV = 0.0;            ///< eq. 6.4, [0, 1]
  double centroidDeviationU = 0.0;  ///< eq. 6.5 as |mean(u) - u0|, pixels
  double centroidDeviationV = 0.0;
  double meanAbsoluteOffsetU = 0.0;  ///< eq. 6.5 as printed: mean |u_i - u0|, pixels
  double meanAbsoluteOffsetV = 0.0;
  double varianceU = 0.0;  ///< eq. 6.6, pixels²
  double varianceV = 0.0;
  double centroidDeviationUNorm = 0.0;  ///< centroidDeviationU / (width / 2)
  double centroidDeviationVNorm = 0.0;
  double spreadU = 0.0;  ///< varianceU / (width² / 12)
  double spreadV = 0.0;
};

/// Entropy of positions along one axis over `bins` equal cells of [-0.5, extent - 0.5],
/// log base `bins` (eq. 6.3 / 6.4). VisionError for extent <= 0 or bins < 2.
double axisEntropy(const std::vector<float>& positions, int extent, int bins = 10);

/// Criteria of image positions (eq. 6.3 - 6.6). VisionError for an image without size.
ViewCriteria viewCriteria(const std::vector<cv::Point2f>& points, const CriteriaImage& image,
                          int bins = 10);
ViewCriteria viewCriteria(const FeatureSet& features, const CriteriaImage& image, int bins = 10);

/// n_min and n_max of eq. 6.2. The thesis fixes n_max = 40 and leaves n_min open; 3 is the
/// fewest non-collinear points 6-DOF servoing needs (sec. 6.1).
struct CorrespondenceLimits {
  std::size_t nMin = 3;
  std::size_t nMax = 40;
};

/// C_n (eq. 6.2): 0 below n_min, n / n_max from n_min up to n_max, 1 from n_max on.
double normalisedCorrespondences(std::size_t n, const CorrespondenceLimits& limits = {});

/// Criteria of a matched (current, reference) pair: the number of correspondences and the
/// distribution of the matched features in each image.
struct CorrespondenceCriteria {
  std::size_t correspondences = 0;         ///< C(I) = n
  double normalisedCorrespondences = 0.0;  ///< C_n(I), eq. 6.2
  ViewCriteria current;                    ///< of the matched features at their current positions
  ViewCriteria reference;                  ///< of the same matches at their reference positions
};

/// `matches` pair current.features[query] with reference.features[train] (Matcher::match with
/// the current view as query). VisionError for an index out of range.
CorrespondenceCriteria correspondenceCriteria(
    const FeatureSet& current, const CriteriaImage& currentImage, const FeatureSet& reference,
    const CriteriaImage& referenceImage, const std::vector<FeatureMatch>& matches,
    const CorrespondenceLimits& limits = {}, int bins = 10);

}  // namespace visnav::vision
