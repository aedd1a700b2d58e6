#include "visnav/vision/reference_feature_selection.h"

#include <algorithm>
#include <cmath>
#include <opencv2/calib3d.hpp>

#include "visnav/vision/orientation_change.h"
#include "visnav/vision/vision_error.h"

namespace visnav::vision {

namespace {

/// Sampson distance (pixels) of the correspondence x1 <-> x2 to F with x2^T F x1 = 0.
double sampsonDistance(const cv::Matx33d& F, cv::Point2f a, cv::Point2f b) {
  const cv::Vec3d x1(a.x, a.y, 1.0), x2(b.x, b.y, 1.0);
  const cv::Vec3d fx1 = F * x1;
  const cv::Vec3d ftx2 = F.t() * x2;
  const double e = x2.dot(fx1);
  const double d = fx1[0] * fx1[0] + fx1[1] * fx1[1] + ftx2[0] * ftx2[0] + ftx2[1] * ftx2[1];
  return d > 0 ? std::abs(e) / std::sqrt(d) : 0.0;
}

}  // namespace

std::vector<std::size_t> angularCriterion(const FeatureSet& query, const FeatureSet& train,
                                          const std::vector<FeatureMatch>& matches,
                                          double toleranceDeg,
                                          std::optional<double>* medianChangeDeg) {
  const auto changes = orientationChanges(query, train, matches);
  const auto median = circularMedianDegrees(changes);
  if (medianChangeDeg) *medianChangeDeg = median;
  std::vector<std::size_t> kept;
  if (!median) return kept;
  for (std::size_t i = 0; i < changes.size(); ++i)
    if (std::abs(wrapDegrees(changes[i] - *median)) <= toleranceDeg) kept.push_back(i);
  return kept;
}

ReferenceFeatureSelection::ReferenceFeatureSelection(ReferenceFeatureSelectionSettings settings)
    : settings_(settings) {}

std::vector<int> ReferenceFeatureSelection::rejectSelfSimilar(const FeatureSet& reference) const {
  const auto nearest = nearestOtherDistances(reference);
  std::vector<float> finite;
  for (float d : nearest)
    if (std::isfinite(d)) finite.push_back(d);
  std::vector<int> kept;
  if (finite.empty()) {  // zero or one feature: nothing to be confused with
    for (int i = 0; i < int(reference.size()); ++i) kept.push_back(i);
    return kept;
  }
  std::nth_element(finite.begin(), finite.begin() + std::ptrdiff_t(finite.size() / 2),
                   finite.end());
  const double threshold = settings_.similarityFraction * finite[finite.size() / 2];
  for (int i = 0; i < int(nearest.size()); ++i)
    if (!(nearest[std::size_t(i)] < threshold)) kept.push_back(i);
  return kept;
}

SelectedReference ReferenceFeatureSelection::selectOffline(
    const FeatureSet& reference, const std::vector<FeatureSet>& auxiliary) const {
  if (int(auxiliary.size()) < settings_.minAuxiliaryViews)
    throw VisionError("ReferenceFeatureSelection: " + std::to_string(auxiliary.size()) +
                      " auxiliary views given, stage 2 needs at least " +
                      std::to_string(settings_.minAuxiliaryViews));
  SelectedReference out;
  out.counts.candidates = int(reference.size());
  out.counts.auxiliaryViews = int(auxiliary.size());
  const std::vector<int> stage1 = rejectSelfSimilar(reference);
  out.counts.afterSimilarity = int(stage1.size());
  const FeatureSet candidates = reference.subset(stage1);

  const Matcher matcher(settings_.matcher);
  std::vector<int> matchedViews(candidates.size(), 0);
  std::vector<char> violated(candidates.size(), 0);
  for (const auto& aux : auxiliary) {
    const auto matches = matcher.match(candidates, aux);
    if (matches.empty()) continue;
    // Angular criterion against the circular median change of all matches of this view.
    const auto angularOk =
        angularCriterion(candidates, aux, matches, settings_.angularToleranceDeg);
    std::vector<char> passes(matches.size(), 0);
    for (auto i : angularOk) passes[i] = 1;
    // Epipolar constraint: F from the angularly consistent matches (RANSAC), Sampson distance.
    std::vector<cv::Point2f> p1, p2;
    for (auto i : angularOk) {
      p1.push_back(candidates.features[std::size_t(matches[i].query)].point());
      p2.push_back(aux.features[std::size_t(matches[i].train)].point());
    }
    cv::Mat F;
    if (p1.size() >= 8)
      F = cv::findFundamentalMat(p1, p2, cv::FM_RANSAC, settings_.maxSampsonPx, 0.999);
    const bool haveF = F.rows == 3 && F.cols == 3;
    const cv::Matx33d Fm = haveF ? cv::Matx33d(F) : cv::Matx33d::eye();
    for (std::size_t i = 0; i < matches.size(); ++i) {
      const auto q = std::size_t(matches[i].query);
      ++matchedViews[q];
      bool ok = passes[i];
      // Without a fundamental matrix (fewer than 8 consistent matches) the view cannot
      // confirm the epipolar constraint: its matches do not count as confirmations.
      if (!haveF) {
        --matchedViews[q];
      } else if (ok && sampsonDistance(Fm, candidates.features[q].point(),
                                       aux.features[std::size_t(matches[i].train)].point()) >
                           settings_.maxSampsonPx) {
        ok = false;
      }
      if (!ok) violated[q] = 1;
    }
  }
  std::vector<int> stage2;
  for (std::size_t i = 0; i < candidates.size(); ++i)
    if (!violated[i] && matchedViews[i] >= settings_.minMatchedViews) stage2.push_back(int(i));
  out.features = candidates.subset(stage2);
  for (int i : stage2) out.indices.push_back(stage1[std::size_t(i)]);
  out.counts.afterMultiView = int(stage2.size());
  out.reference = reference;
  return out;
}

OnlineSelection ReferenceFeatureSelection::selectOnline(const FeatureSet& current,
                                                        const SelectedReference& selected) const {
  // Ratio test against the whole reference view, so that a current feature resembling both a
  // selected feature and a rejected twin stays ambiguous; then keep the matches that land on
  // selected features (train = index into selected.features).
  std::vector<int> selectedOf(selected.reference.size(), -1);
  for (std::size_t i = 0; i < selected.indices.size(); ++i) {
    const auto r = std::size_t(selected.indices[i]);
    if (r < selectedOf.size()) selectedOf[r] = int(i);
  }
  std::vector<FeatureMatch> matches;
  const auto all = Matcher(settings_.matcher).match(current, selected.reference);
  for (auto m : all) {
    m.train = selectedOf[std::size_t(m.train)];
    if (m.train >= 0) matches.push_back(m);
  }
  // The epipolar geometry comes from all matches against the reference view: far from the
  // auxiliary views few selected features match (7 at 28 deg), fewer than the 8 a fundamental
  // matrix needs, and the check would silently be skipped (errata, sec. 5.1 stage 3).
  return finishOnline(current, selected.features, matches, &selected.reference, &all);
}

OnlineSelection ReferenceFeatureSelection::finishOnline(
    const FeatureSet& current, const FeatureSet& selected, std::vector<FeatureMatch> matches,
    const FeatureSet* estimationTrain, const std::vector<FeatureMatch>* estimation) const {
  OnlineSelection out;
  out.matched = int(matches.size());
  const auto kept = angularCriterion(current, selected, matches, settings_.angularToleranceDeg,
                                     &out.medianChangeDeg);
  for (auto i : kept) out.matches.push_back(matches[i]);
  if (settings_.onlineEpipolar) {
    if (estimationTrain && estimation) {
      std::vector<FeatureMatch> consistent;
      for (auto i :
           angularCriterion(current, *estimationTrain, *estimation, settings_.angularToleranceDeg))
        consistent.push_back((*estimation)[i]);
      out.matches = epipolarInliers(current, selected, out.matches, *estimationTrain, consistent);
    } else {
      out.matches = epipolarInliers(current, selected, out.matches, selected, out.matches);
    }
  }
  out.survivors = int(out.matches.size());
  return out;
}

std::vector<FeatureMatch> ReferenceFeatureSelection::epipolarInliers(
    const FeatureSet& query, const FeatureSet& train, const std::vector<FeatureMatch>& matches,
    const FeatureSet& estimationTrain, const std::vector<FeatureMatch>& estimation) const {
  if (estimation.size() < 8) return matches;
  std::vector<cv::Point2f> e1, e2;
  for (const auto& m : estimation) {
    e1.push_back(estimationTrain.features[std::size_t(m.train)].point());
    e2.push_back(query.features[std::size_t(m.query)].point());
  }
  const cv::Mat F = cv::findFundamentalMat(e1, e2, cv::FM_RANSAC, settings_.maxSampsonPx, 0.999);
  if (F.rows != 3 || F.cols != 3) return matches;
  const cv::Matx33d Fm(F);
  std::vector<FeatureMatch> out;
  for (const auto& m : matches)
    if (sampsonDistance(Fm, train.features[std::size_t(m.train)].point(),
                        query.features[std::size_t(m.query)].point()) <= settings_.maxSampsonPx)
      out.push_back(m);
  return out;
}

OnlineSelection ReferenceFeatureSelection::selectOnline(const FeatureSet& current,
                                                        const FeatureSet& selectedReference) const {
  return finishOnline(current, selectedReference,
                      Matcher(settings_.matcher).match(current, selectedReference));
}

}  // namespace visnav::vision
