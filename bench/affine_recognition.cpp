#include "affine_recognition.h"

#include <cmath>
#include <numbers>
#include <random>

namespace visnav::bench {

AffineRecognition affineRecognition(const sim::FeatureScene& scene, double minTilt, double maxTilt,
                                    std::uint64_t seed) {
  AffineRecognition r;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(minTilt, maxTilt);
  int n = 0;
  for (const auto& f : scene.features) n = std::max(n, f.id + 1);
  r.tolerance.assign(std::size_t(n), float(minTilt));
  for (const auto& f : scene.features) r.tolerance[std::size_t(f.id)] = float(u(rng));
  return r;
}

viewgraph::ViewImage recognitionImage(const sim::ProjectedView& view,
                                      const sim::FeatureScene& scene,
                                      const AffineRecognition& recognition,
                                      const geometry::CameraIntrinsics& camera,
                                      const Eigen::Isometry3d& wMc) {
  viewgraph::ViewImage out{view.features, view.ids};
  const Eigen::Isometry3d cMw = wMc.inverse();
  cv::Mat d(int(view.ids.size()), 4, CV_32F);
  for (int i = 0; i < int(view.ids.size()); ++i) {
    const auto& sf = scene.features[std::size_t(view.ids[std::size_t(i)])];
    const Eigen::Vector3d p = cMw * sf.position;
    // The projection's Jacobian at the feature times its surface axes: the local affine image.
    Eigen::Matrix<double, 2, 3> j;
    j << camera.fx / p.z(), 0, -camera.fx * p.x() / (p.z() * p.z()), 0, camera.fy / p.z(),
        -camera.fy * p.y() / (p.z() * p.z());
    Eigen::Matrix<double, 3, 2> axes;
    axes << sf.direction, sf.normal.cross(sf.direction);
    const Eigen::Matrix2d a = j * cMw.linear() * axes;
    // Its shape a a^T in the keypoint's frame (rotated by -phi), normalised to determinant 1.
    const double phi = view.features.features[std::size_t(i)].phi * std::numbers::pi / 180.0;
    const Eigen::Matrix2d r = Eigen::Rotation2Dd(-phi).toRotationMatrix();
    Eigen::Matrix2d m = r * a * a.transpose() * r.transpose();
    m /= std::sqrt(std::max(1e-300, m.determinant()));
    d.at<float>(i, 0) = float(m(0, 0));
    d.at<float>(i, 1) = float(m(0, 1));
    d.at<float>(i, 2) = float(m(1, 1));
    d.at<float>(i, 3) = recognition.tolerance[std::size_t(sf.id)];
  }
  out.features.descriptors = d;
  return out;
}

double transitionTilt(const float* a, const float* b) {
  // Eigenvalues of A^-1 B for symmetric A, B of determinant 1: lambda lambda' = 1, so the larger
  // one is the ratio of the affine change's singular values.
  const double trace = double(a[2]) * b[0] - 2.0 * double(a[1]) * b[1] + double(a[0]) * b[2];
  const double h = 0.5 * trace;
  return h + std::sqrt(std::max(0.0, h * h - 1.0));
}

viewgraph::FeatureMatcher affineRecognitionMatcher(int labels) {
  return [labels](const viewgraph::ViewImage& current, const viewgraph::ViewImage& reference) {
    std::vector<vision::FeatureMatch> m;
    if (current.labels.size() != current.features.size() ||
        reference.labels.size() != reference.features.size() ||
        current.features.descriptors.cols != 4 || reference.features.descriptors.cols != 4)
      return m;
    std::vector<int> at(std::size_t(labels), -1);
    for (std::size_t i = 0; i < reference.labels.size(); ++i)
      if (reference.labels[i] >= 0 && reference.labels[i] < labels)
        at[std::size_t(reference.labels[i])] = int(i);
    for (std::size_t i = 0; i < current.labels.size(); ++i) {
      const int l = current.labels[i];
      if (l < 0 || l >= labels || at[std::size_t(l)] < 0) continue;
      const int j = at[std::size_t(l)];
      const float* a = current.features.descriptors.ptr<float>(int(i));
      const float* b = reference.features.descriptors.ptr<float>(j);
      const double tilt = transitionTilt(a, b);
      if (tilt <= std::min(a[3], b[3])) m.push_back({int(i), j, float(tilt), 1.f});
    }
    return m;
  };
}

}  // namespace visnav::bench
