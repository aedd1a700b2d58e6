#include "visnav/vision/view_criteria.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

void checkImage(const CriteriaImage& image) {
  if (image.width <= 0 || image.height <= 0)
    throw VisionError("view criteria: image size " + std::to_string(image.width) + "x" +
                      std::to_string(image.height) + " is not positive");
}

int cellOf(double position, int extent, int bins) {
  // The image spans [-0.5, extent - 0.5]; outside positions go to the border cells.
  const int cell = static_cast<int>(std::floor((position + 0.5) * bins / extent));
  return std::clamp(cell, 0, bins - 1);
}

}  // namespace

double axisEntropy(const std::vector<float>& positions, int extent, int bins) {
  if (extent <= 0) throw VisionError("axis entropy: extent " + std::to_string(extent) + " <= 0");
  if (bins < 2) throw VisionError("axis entropy: " + std::to_string(bins) + " bins (need >= 2)");
  if (positions.empty()) return 0.0;
  std::vector<std::size_t> histogram(static_cast<std::size_t>(bins), 0);
  for (float p : positions) ++histogram[static_cast<std::size_t>(cellOf(p, extent, bins))];
  const double n = static_cast<double>(positions.size());
  const double logN = std::log(static_cast<double>(bins));
  double entropy = 0.0;
  for (std::size_t count : histogram) {
    if (count == 0) continue;                         // 0 log 0 = 0
    const double h = static_cast<double>(count) / n;  // H_u(i): relative frequency
    entropy -= h * std::log(h) / logN;                // eq. 6.3 / 6.4, log base N
  }
  return std::max(0.0, entropy);
}

ViewCriteria viewCriteria(const std::vector<cv::Point2f>& points, const CriteriaImage& image,
                          int bins) {
  checkImage(image);
  ViewCriteria c;
  c.count = points.size();
  if (points.empty()) return c;
  std::vector<float> us, vs;
  us.reserve(points.size());
  vs.reserve(points.size());
  double sumU = 0, sumV = 0, absU = 0, absV = 0;
  for (const auto& p : points) {
    us.push_back(p.x);
    vs.push_back(p.y);
    sumU += p.x;
    sumV += p.y;
    absU += std::abs(p.x - image.u0);
    absV += std::abs(p.y - image.v0);
  }
  const double n = static_cast<double>(points.size());
  c.entropyU = axisEntropy(us, image.width, bins);   // eq. 6.3
  c.entropyV = axisEntropy(vs, image.height, bins);  // eq. 6.4
  const double meanU = sumU / n, meanV = sumV / n;
  c.centroidDeviationU = std::abs(meanU - image.u0);  // eq. 6.5, as the text defines it
  c.centroidDeviationV = std::abs(meanV - image.v0);
  c.meanAbsoluteOffsetU = absU / n;  // eq. 6.5 as printed
  c.meanAbsoluteOffsetV = absV / n;
  double varU = 0, varV = 0;
  for (const auto& p : points) {
    varU += (p.x - meanU) * (p.x - meanU);
    varV += (p.y - meanV) * (p.y - meanV);
  }
  c.varianceU = varU / n;  // eq. 6.6
  c.varianceV = varV / n;
  const double w = image.width, h = image.height;
  c.centroidDeviationUNorm = c.centroidDeviationU / (0.5 * w);
  c.centroidDeviationVNorm = c.centroidDeviationV / (0.5 * h);
  c.spreadU = c.varianceU / (w * w / 12.0);
  c.spreadV = c.varianceV / (h * h / 12.0);
  return c;
}

ViewCriteria viewCriteria(const FeatureSet& features, const CriteriaImage& image, int bins) {
  return viewCriteria(features.points(), image, bins);
}

double normalisedCorrespondences(std::size_t n, const CorrespondenceLimits& limits) {
  // eq. 6.2; the boundaries n = n_min and n = n_max, open in the thesis, belong to the middle
  // case and to the saturated case.
  if (n < limits.nMin) return 0.0;
  if (limits.nMax == 0 || n >= limits.nMax) return 1.0;
  return static_cast<double>(n) / static_cast<double>(limits.nMax);
}

CorrespondenceCriteria correspondenceCriteria(const FeatureSet& current,
                                              const CriteriaImage& currentImage,
                                              const FeatureSet& reference,
                                              const CriteriaImage& referenceImage,
                                              const std::vector<FeatureMatch>& matches,
                                              const CorrespondenceLimits& limits, int bins) {
  std::vector<cv::Point2f> cur, ref;
  cur.reserve(matches.size());
  ref.reserve(matches.size());
  for (const auto& m : matches) {
    if (m.query < 0 || static_cast<std::size_t>(m.query) >= current.size() || m.train < 0 ||
        static_cast<std::size_t>(m.train) >= reference.size())
      throw VisionError("correspondence criteria: match (" + std::to_string(m.query) + ", " +
                        std::to_string(m.train) + ") is outside the feature sets (" +
                        std::to_string(current.size()) + ", " + std::to_string(reference.size()) +
                        ")");
    cur.push_back(current.features[static_cast<std::size_t>(m.query)].point());
    ref.push_back(reference.features[static_cast<std::size_t>(m.train)].point());
  }
  CorrespondenceCriteria c;
  c.correspondences = matches.size();                                               // C(I)
  c.normalisedCorrespondences = normalisedCorrespondences(matches.size(), limits);  // eq. 6.2
  c.current = viewCriteria(cur, currentImage, bins);
  c.reference = viewCriteria(ref, referenceImage, bins);
  return c;
}

}  // namespace visnav::vision
