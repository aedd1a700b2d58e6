#pragma once
// The M-estimator of sec. 6.5 (eq. 6.10, 6.11): the Geman-McClure error function, its weight for
// iteratively reweighted least squares, and the scale sigma_e adapted to the residual
// distribution (1.4826 x the median absolute residual, a consistent estimate of a Gaussian's
// standard deviation). Used to aggregate the pose estimates of many feature triangles.

#include <Eigen/Core>
#include <vector>

namespace visnav::viewgraph {

/// eq. 6.11: rho = e^2 / (sigma^2 + e^2); quadratic for small residuals, flat (1) for large ones.
double gemanMcClureRho(double residual, double sigma);
/// The IRLS weight of a residual, psi(e) / e with psi = d rho / d e, scaled to 1 at e = 0:
/// sigma^4 / (sigma^2 + e^2)^2.
double gemanMcClureWeight(double residual, double sigma);
/// sigma_e = 1.4826 x median(|e_i|), at least `floor` (a perfect fit would give 0).
double robustSigma(const std::vector<double>& residuals, double floor);

struct MEstimatorSettings {
  int maxIterations = 50;
  double tolerance = 1e-9;  ///< stop when the estimate moves less than this
  double minSigma = 1e-6;   ///< floor of sigma_e, in the samples' unit
  /// sigma_e = scale x robustSigma(residuals): the tuning constant of the error function. At 1
  /// a residual of one standard deviation keeps a quarter of its weight, which loses accuracy
  /// on clean data; 2 keeps 64 % (measured: docs/look-then-move.md).
  double scale = 2.0;
};

struct MEstimate {
  Eigen::VectorXd value;  ///< Theta_m
  double sigma = 0.0;     ///< sigma_e at the end
  int iterations = 0;
  std::vector<double> weights;  ///< per sample, at the end (0 = rejected, 1 = fully counted)
};

/// eq. 6.10 for a location: Theta_m minimising sum_i rho(|x_i - Theta_m|, sigma_e), the residual
/// being the Euclidean distance of sample i (all samples of one dimension). Starts from the
/// coordinate-wise median; sigma_e is re-estimated every iteration. ViewGraphError when there
/// are no samples or their dimensions differ.
MEstimate mEstimateLocation(const std::vector<Eigen::VectorXd>& samples,
                            const MEstimatorSettings& settings = {});

}  // namespace visnav::viewgraph
