// Look-then-move's estimator without a scene (sec. 6.5, issue 8 item 6): the M-estimator of
// eq. 6.10/6.11, interior angles and triangles, the interpolation on synthetic angles with a known
// answer, the radius curves, the angles' noise and SII weighted by it (against every triangle
// equal), the radius's and the direction's standard errors against their spread, the radius from
// the features' scale, and bad input. The scene experiments are test_look_then_move.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <random>

#include "visnav/sim/view_hemisphere.h"
#include "visnav/viewgraph/view_interpolation.h"
#include "visnav/viewgraph/viewgraph_error.h"

using namespace visnav;
using namespace visnav::viewgraph;

namespace {

Eigen::Isometry3d at(double az, double el, double r) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = r * viewDirection(az, el);
  return p;
}

/// Synthetic feature triangles whose angles are exactly the models: linear in the barycentric
/// coordinates (eq. 6.9) and, per neighbour, m exp(b r) along the radius (SII). `fsi` is the
/// current view at the middle radius over its three neighbours there, `sii` at `rq` over nine.
struct SyntheticAngles {
  std::vector<double> radii{0.18, 0.235, 0.29};
  TriangleAngles sii, fsi;
};

/// Angles exactly on `model`'s curves: m exp(b r), or m (1 + 0.02 b / r) for the 1 / r models.
SyntheticAngles syntheticAngles(int n, const Eigen::Vector3d& truth, double rq, std::uint64_t seed,
                                RadiusModel curve = RadiusModel::InverseRadius) {
  SyntheticAngles out;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> m(40.0, 80.0), b(-1.5, 1.5);
  const auto count = static_cast<std::size_t>(n);
  std::vector<std::array<Eigen::Vector3d, 3>> ms(count), bs(count);
  for (int t = 0; t < n; ++t)
    for (int j = 0; j < 3; ++j) {
      ms[std::size_t(t)][std::size_t(j)] = {m(rng), m(rng), m(rng)};
      bs[std::size_t(t)][std::size_t(j)] = {b(rng), b(rng), b(rng)};
    }
  const auto model = [&](int t, int j, double r) {
    const auto& m0 = ms[std::size_t(t)][std::size_t(j)];
    const auto& b0 = bs[std::size_t(t)][std::size_t(j)];
    if (curve == RadiusModel::Exponential)
      return Eigen::Vector3d((m0.array() * (b0.array() * r).exp()).matrix());
    return Eigen::Vector3d((m0.array() * (1.0 + 0.02 / r * b0.array())).matrix());
  };
  const auto current = [&](int t, const Eigen::Vector3d& l, double r) {
    return Eigen::Vector3d(l(0) * model(t, 0, r) + l(1) * model(t, 1, r) + l(2) * model(t, 2, r));
  };
  out.sii.reference.resize(9);
  out.fsi.reference.resize(3);
  for (int t = 0; t < n; ++t) {
    out.sii.current.push_back(current(t, truth, rq));
    out.fsi.current.push_back(current(t, truth, out.radii[1]));
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < 3; ++k)
        out.sii.reference[std::size_t(j * 3 + k)].push_back(model(t, j, out.radii[std::size_t(k)]));
      out.fsi.reference[std::size_t(j)].push_back(model(t, j, out.radii[1]));
    }
  }
  return out;
}

}  // namespace

class TestViewInterpolation : public QObject {
  Q_OBJECT

 private slots:
  void mEstimatorSuppressesOutliers() {
    std::vector<Eigen::VectorXd> s;
    for (int i = 0; i < 40; ++i) s.push_back(Eigen::VectorXd::Constant(1, 10.0 + 0.01 * (i % 5)));
    for (int i = 0; i < 10; ++i) s.push_back(Eigen::VectorXd::Constant(1, 100.0 + i));
    double mean = 0;
    for (const auto& v : s) mean += v(0) / double(s.size());
    const auto m = mEstimateLocation(s);
    qInfo("M-estimate %.4f (sigma %.4f, %d iterations), mean %.4f", m.value(0), m.sigma,
          m.iterations, mean);
    QVERIFY(std::abs(m.value(0) - 10.02) < 0.01);
    QVERIFY(std::abs(mean - 10.02) > 10.0);  // the plain mean is pulled away by the outliers
    QVERIFY(m.weights.back() < 1e-3 && m.weights[2] > 0.9);
    QCOMPARE(gemanMcClureRho(0.0, 1.0), 0.0);
    QCOMPARE(gemanMcClureRho(1.0, 1.0), 0.5);
    QVERIFY(gemanMcClureRho(1e6, 1.0) < 1.0 && gemanMcClureRho(1e6, 1.0) > 0.999);
    QCOMPARE(robustSigma({1.0, -1.0, 2.0}, 1e-9), 1.4826);
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, mEstimateLocation({}));
  }

  void interiorAnglesAndTriangles() {
    const auto a = interiorAngles({0, 0}, {1, 0}, {0.5f, float(std::sqrt(3.0) / 2)});
    for (int i = 0; i < 3; ++i) QVERIFY(std::abs(a(i) - 60.0) < 1e-4);
    const auto r = interiorAngles({0, 0}, {2, 0}, {0, 2});
    QVERIFY(std::abs(r(0) - 90.0) < 1e-6 && std::abs(r(1) - 45.0) < 1e-6);
    QVERIFY(!interiorAngles({1, 1}, {1, 1}, {2, 3}).allFinite());
    // A jittered 7 x 7 lattice: triangles with all angles in [30, 90], deterministic.
    std::vector<cv::Point2f> p;
    for (int y = 0; y < 7; ++y)
      for (int x = 0; x < 7; ++x)
        p.emplace_back(float(10 * x + ((x * 7 + y * 3) % 5) * 0.4),
                       float(10 * y + ((x * 3 + y * 5) % 5) * 0.4));
    TriangleSettings s;
    const auto t = equilateralTriangles(p, s);
    qInfo("%zu triangles", t.size());
    QVERIFY(t.size() >= 20);
    for (const auto& k : t) {
      const auto ang =
          interiorAngles(p[std::size_t(k[0])], p[std::size_t(k[1])], p[std::size_t(k[2])]);
      QVERIFY(ang.minCoeff() >= 30.0 && ang.maxCoeff() <= 90.0);
    }
    QCOMPARE(equilateralTriangles(p, s), t);
    s.maxTriangles = 5;
    QCOMPARE(int(equilateralTriangles(p, s).size()), 5);
  }

  void viewTriangleGeometry() {
    const ViewTriangle t{viewDirection(0, 40), viewDirection(10, 40), viewDirection(5, 50)};
    const Eigen::Vector3d l(0.2, 0.3, 0.5);
    const auto back = barycentric(t, interpolateDirection(t, l));
    QVERIFY(back && (*back - l).norm() < 1e-9);
    QVERIFY(insideTriangle(l) && !insideTriangle({1.2, -0.1, -0.1}));
    QVERIFY(insideTriangle(clampToTriangle({1.2, -0.1, -0.1}), 1e-12));
    QCOMPARE(azimuthDifferenceDeg(179.0, -179.0), -2.0);
    std::vector<Eigen::Vector3d> grid;
    for (int el = 20; el <= 60; el += 10)
      for (int az = -40; az <= 40; az += 10) grid.push_back(viewDirection(az, el));
    const auto e = enclosingTriangle(grid, viewDirection(12, 33));
    QVERIFY(e.has_value());
    const ViewTriangle et{grid[std::size_t((*e)[0])], grid[std::size_t((*e)[1])],
                          grid[std::size_t((*e)[2])]};
    QVERIFY(insideTriangle(*barycentric(et, viewDirection(12, 33))));
  }

  void interpolationRecoversAKnownViewpoint() {
    // 40 triangles whose angles are exactly the models.
    const Eigen::Vector3d truth(0.25, 0.45, 0.30);
    const double rq = 0.21;
    const int n = 40;
    // Either radius model recovers angles that follow it exactly.
    for (const auto curve : {RadiusModel::Exponential, RadiusModel::InverseRadius}) {
      const auto own = syntheticAngles(n, truth, rq, 3, curve);
      PoseEstimationSettings c;
      c.radiusModel = curve;
      const auto e = scaleInvariantInterpolation(own.sii, own.radii, c);
      QVERIFY(e.ok && (e.lambda - truth).norm() < 1e-4 && std::abs(e.radius - rq) < 1e-5);
    }
    auto synthetic = syntheticAngles(n, truth, rq, 3);
    const auto& radii = synthetic.radii;
    auto &sii = synthetic.sii, &fsi = synthetic.fsi;
    PoseEstimationSettings s;
    const auto f = fixedScaleInterpolation(fsi, s);
    QVERIFY(f.ok);
    QVERIFY((f.lambda - truth).norm() < 1e-6);
    const auto e = scaleInvariantInterpolation(sii, radii, s);
    qInfo("SII exact: lambda error %.2e, radius error %.4f mm", (e.lambda - truth).norm(),
          1000 * std::abs(e.radius - rq));
    QVERIFY(e.ok);
    QVERIFY((e.lambda - truth).norm() < 1e-4);
    QVERIFY(std::abs(e.radius - rq) < 1e-5);
    // A quarter of the triangles corrupted by 15 deg: the M-estimator keeps the answer, plain
    // averaging and plain least squares do not (the negative control).
    for (int t = 0; t < n; t += 4)
      sii.current[std::size_t(t)](0) += 15.0, fsi.current[std::size_t(t)](1) += 15.0;
    const auto fr = fixedScaleInterpolation(fsi, s);
    const auto er = scaleInvariantInterpolation(sii, radii, s);
    s.robust = false;
    const auto fp = fixedScaleInterpolation(fsi, s);
    const auto ep = scaleInvariantInterpolation(sii, radii, s);
    qInfo(
        "with outliers: FSI lambda error %.4f robust, %.4f plain; SII %.4f / %.2f mm robust, "
        "%.4f / %.2f mm plain",
        (fr.lambda - truth).norm(), (fp.lambda - truth).norm(), (er.lambda - truth).norm(),
        1000 * std::abs(er.radius - rq), (ep.lambda - truth).norm(),
        1000 * std::abs(ep.radius - rq));
    QVERIFY((fr.lambda - truth).norm() < 1e-3);
    QVERIFY((er.lambda - truth).norm() < 1e-3 && std::abs(er.radius - rq) < 1e-4);
    QVERIFY((fp.lambda - truth).norm() > 0.02);
    QVERIFY((ep.lambda - truth).norm() > 0.02 || std::abs(ep.radius - rq) > 2e-3);
    // Too few triangles: no fit.
    TriangleAngles few{{fsi.current[0]},
                       {{fsi.reference[0][0]}, {fsi.reference[1][0]}, {fsi.reference[2][0]}}};
    QVERIFY(!fixedScaleInterpolation(few, s).ok);
    QVERIFY(!scaleInvariantInterpolation(sii, {0.2}, s).ok);  // one radius
    // SII's three unknowns need minScaleInvariantTriangles (10) triangles: 9 exact ones give
    // no fit, 10 recover the viewpoint.
    s.robust = true;
    const auto firstTriangles = [&](int count) {
      TriangleAngles t = sii;
      for (int t0 = 0; t0 < n; t0 += 4) t.current[std::size_t(t0)](0) -= 15.0;  // uncorrupt
      t.current.resize(std::size_t(count));
      for (auto& r : t.reference) r.resize(std::size_t(count));
      return t;
    };
    const auto nine = scaleInvariantInterpolation(firstTriangles(9), radii, s);
    QVERIFY(!nine.ok);
    QVERIFY2(nine.failure == "9 usable feature triangles (need 10)", nine.failure.c_str());
    const auto ten = scaleInvariantInterpolation(firstTriangles(10), radii, s);
    QVERIFY(ten.ok && (ten.lambda - truth).norm() < 1e-4 && std::abs(ten.radius - rq) < 1e-5);
  }

  void radiusCurveFollowsPerspective() {
    // 1.5 cm triangles on the box's top face and on its +x side, seen from cameras looking at
    // the centre at 20-80 deg of elevation: each RadiusCurve fitted through the reference radii
    // 180 / 235 / 290 mm, then compared with the true angles at four radii in between. The
    // angles depart from their affine values with the triangle's size over the distance, so
    // m + c / r follows them where the thesis's m exp(b r) (the negative control) bends away.
    const std::vector<double> radii{0.18, 0.235, 0.29};
    const auto project = [](const sim::HemispherePose& view, const Eigen::Vector3d& p) {
      const Eigen::Vector3d c = sim::hemisphereCamera(view).inverse() * p;
      return cv::Point2f(float(350.0 * c.x() / c.z()), float(350.0 * c.y() / c.z()));
    };
    std::vector<std::array<Eigen::Vector3d, 3>> triangles;
    for (const double x : {-0.06, 0.0, 0.06})
      for (const double y : {-0.01, 0.01}) {
        std::array<Eigen::Vector3d, 3> top, side;
        for (int k = 0; k < 3; ++k) {
          const double a = 0.3 + 2.1 * k;
          top[std::size_t(k)] = {x + 0.015 * std::cos(a), y + 0.015 * std::sin(a), 0.0225};
          side[std::size_t(k)] = {0.095, y + 0.5 * x + 0.01 * std::cos(a), 0.01 * std::sin(a)};
        }
        triangles.push_back(top), triangles.push_back(side);
      }
    std::map<RadiusModel, double> error;
    int samples = 0;
    for (const double el : {20.0, 35.0, 50.0, 65.0, 80.0})
      for (const auto& tri : triangles) {
        const auto angles = [&](double r) {
          const sim::HemispherePose view{10.0, el, r};
          return interiorAngles(project(view, tri[0]), project(view, tri[1]),
                                project(view, tri[2]));
        };
        std::vector<Eigen::Vector3d> reference;
        for (const double r : radii) reference.push_back(angles(r));
        for (const double r : {0.2, 0.215, 0.255, 0.275}) {
          for (const auto model : {RadiusModel::Exponential, RadiusModel::InverseRadius,
                                   RadiusModel::InverseQuadratic}) {
            const RadiusCurve curve(model, radii);
            error[model] += (curve.at(curve.fit(reference), r) - angles(r)).cwiseAbs().sum();
          }
          samples += 3;
        }
      }
    for (auto& [model, e] : error) e /= samples;
    qInfo("mean angle error between the reference radii: exp %.3f, 1/r %.3f, 1/r^2 %.4f deg",
          error[RadiusModel::Exponential], error[RadiusModel::InverseRadius],
          error[RadiusModel::InverseQuadratic]);
    QVERIFY(error[RadiusModel::InverseRadius] <
            0.85 * error[RadiusModel::Exponential]);  // 0.64 vs 0.82
    // Through three radii the second order is exact at them and closer still between them.
    QVERIFY(error[RadiusModel::InverseQuadratic] < error[RadiusModel::InverseRadius]);
    // Both fits reproduce angles that follow their own model exactly.
    const RadiusCurve inverse(RadiusModel::InverseRadius, radii);
    std::vector<Eigen::Vector3d> exact;
    for (const double r : radii)
      exact.push_back(Eigen::Vector3d(60, 50, 70) + Eigen::Vector3d(1, -2, 1) * (0.01 / r));
    QVERIFY((inverse.at(inverse.fit(exact), 0.25) -
             (Eigen::Vector3d(60, 50, 70) + Eigen::Vector3d(1, -2, 1) * 0.04))
                .norm() < 1e-9);
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, RadiusCurve(RadiusModel::InverseRadius, {0.2}));
  }

  void angleVarianceFollowsTheNoise() {
    // The first-order variance against a Monte Carlo of 1 px corner noise: a 50 px equilateral
    // triangle (9 / L^2 rad^2) and a thin 30-60-90 one.
    std::mt19937_64 rng(5);
    std::normal_distribution<float> px(0.0f, 1.0f);
    const std::array<std::array<cv::Point2f, 3>, 2> shapes{
        {{cv::Point2f(0, 0), {50, 0}, {25, float(25 * std::sqrt(3.0))}},
         {cv::Point2f(0, 0), {60, 0}, {0, float(60 / std::sqrt(3.0))}}}};
    for (const auto& tri : shapes) {
      const auto clean = interiorAngles(tri[0], tri[1], tri[2]);
      double summed = 0.0;
      const int samples = 20000;
      for (int i = 0; i < samples; ++i) {
        const auto noisy = interiorAngles(tri[0] + cv::Point2f(px(rng), px(rng)),
                                          tri[1] + cv::Point2f(px(rng), px(rng)),
                                          tri[2] + cv::Point2f(px(rng), px(rng)));
        summed += (noisy - clean).squaredNorm() / samples;
      }
      const double predicted = interiorAngleVariance(tri[0], tri[1], tri[2]);
      qInfo("angle variance: predicted %.4f deg^2, measured %.4f", predicted, summed);
      QVERIFY(std::abs(predicted - summed) < 0.05 * summed);
    }
    const double deg = 180.0 / M_PI;
    QVERIFY(std::abs(interiorAngleVariance(shapes[0][0], shapes[0][1], shapes[0][2]) -
                     9.0 / 2500.0 * deg * deg) < 1e-3);
    QVERIFY(std::isnan(interiorAngleVariance({1, 1}, {1, 1}, {2, 3})));
  }

  void siiWeightsTrianglesByTheirAngleNoise() {
    // Triangles from 12 to 120 px, their angles with the noise of 0.5 px corners. Plain least
    // squares weighted by the angles' inverse variance beats every triangle counting the same
    // (the control); with the M-estimator, whose Geman-McClure weights already discount the
    // noisiest triangles, the weighting still gains.
    const Eigen::Vector3d truth(0.25, 0.45, 0.30);
    const double rq = 0.21;
    const int trials = 20, n = 60;
    std::array<double, 4> lambdaError{}, radiusMm{};  // plain weighted / equal, robust w / e
    for (int trial = 0; trial < trials; ++trial) {
      auto a = syntheticAngles(n, truth, rq, 100 + std::uint64_t(trial));
      std::mt19937_64 rng(200 + std::uint64_t(trial));
      std::uniform_real_distribution<double> side(12.0, 120.0);
      std::normal_distribution<double> unit(0.0, 1.0);
      for (int t = 0; t < n; ++t) {
        const float l = float(side(rng));
        const double v = 0.25 * interiorAngleVariance({0, 0}, {l, 0}, {0.5f * l, 0.866f * l});
        a.sii.variance.push_back(v);
        a.sii.current[std::size_t(t)] +=
            std::sqrt(v / 3.0) * Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
      }
      for (int k = 0; k < 4; ++k) {
        PoseEstimationSettings s;
        s.robust = k >= 2;
        s.weightByAngleVariance = k % 2 == 0;
        const auto fit = scaleInvariantInterpolation(a.sii, a.radii, s);
        QVERIFY(fit.ok);
        lambdaError[std::size_t(k)] += (fit.lambda - truth).norm() / trials;
        radiusMm[std::size_t(k)] += 1000 * std::abs(fit.radius - rq) / trials;
      }
    }
    qInfo(
        "noisy triangles, lambda error / radius: plain weighted %.4f / %.2f mm, equal %.4f / "
        "%.2f mm; robust weighted %.4f / %.2f mm, equal %.4f / %.2f mm",
        lambdaError[0], radiusMm[0], lambdaError[1], radiusMm[1], lambdaError[2], radiusMm[2],
        lambdaError[3], radiusMm[3]);
    QVERIFY(lambdaError[0] < 0.8 * lambdaError[1]);
    QVERIFY(radiusMm[0] < radiusMm[1]);
    QVERIFY(lambdaError[2] < lambdaError[3]);
  }

  void siiReportsHowWellTheAnglesFixTheRadius() {
    // The fit's radius standard error against the spread of its radius over noisy trials: the
    // angles of the synthetic triangles change by up to 16 % over the radii, and 0.2 deg of
    // angle noise leaves the radius a few mm loose. When every angle is the same on all three
    // radii (a fronto-parallel face: the image only scales) the radius is not observed, and the
    // standard error says so (the estimator then takes FSI's estimate, `requireObservableRadius`).
    const Eigen::Vector3d truth(0.25, 0.45, 0.30);
    const double rq = 0.21;
    const int trials = 30, n = 30;
    double squares = 0.0, stdError = 0.0, flatStdError = 0.0;
    for (int trial = 0; trial < trials; ++trial) {
      auto a = syntheticAngles(n, truth, rq, 400 + std::uint64_t(trial));
      auto flat = a;
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k)
          flat.sii.reference[std::size_t(j * 3 + k)] = a.sii.reference[std::size_t(j * 3 + 1)];
      std::mt19937_64 rng(500 + std::uint64_t(trial));
      std::normal_distribution<double> noise(0.0, 0.2);
      for (int t = 0; t < n; ++t) {
        const Eigen::Vector3d e(noise(rng), noise(rng), noise(rng));
        a.sii.current[std::size_t(t)] += e;
        flat.sii.current[std::size_t(t)] = truth(0) * flat.sii.reference[1][std::size_t(t)] +
                                           truth(1) * flat.sii.reference[4][std::size_t(t)] +
                                           truth(2) * flat.sii.reference[7][std::size_t(t)] + e;
      }
      PoseEstimationSettings s;
      const auto fit = scaleInvariantInterpolation(a.sii, a.radii, s);
      const auto loose = scaleInvariantInterpolation(flat.sii, flat.radii, s);
      QVERIFY(fit.ok && loose.ok);
      squares += (fit.radius - rq) * (fit.radius - rq) / trials;
      stdError += fit.radiusStdError / trials;
      flatStdError += std::min(1.0, loose.radiusStdError) / trials;
    }
    const double rms = std::sqrt(squares), nearest = 0.055 / std::sqrt(12.0);
    qInfo(
        "radius: rms error %.2f mm, mean standard error %.2f mm; angles flat in r: %.0f mm "
        "(the nearest hemisphere's %.1f mm)",
        1000 * rms, 1000 * stdError, 1000 * flatStdError, 1000 * nearest);
    QVERIFY(stdError > 0.5 * rms && stdError < 2.0 * rms);  // calibrated
    QVERIFY(stdError < 0.5 * nearest);
    QVERIFY(flatStdError > 3.0 * nearest);
  }

  void interpolationReportsHowWellTheAnglesFixTheDirection() {
    // FSI's and SII's covariance of the barycentric coordinates against their spread over noisy
    // trials (0.2 deg of angle noise on 30 triangles), and the direction's standard error that
    // follows from it against the directions' error on a triangle of reference directions 10 deg
    // apart.
    const Eigen::Vector3d truth(0.25, 0.45, 0.30);
    const double rq = 0.21;
    const int trials = 40, n = 30;
    const ViewTriangle tri{viewDirection(0, 40), viewDirection(12, 40), viewDirection(6, 50)};
    const Eigen::Vector3d truthDirection = interpolateDirection(tri, truth);
    const auto arcDeg = [&](const Eigen::Vector3d& lambda) {
      const double c = std::clamp(interpolateDirection(tri, lambda).dot(truthDirection), -1.0, 1.0);
      return std::acos(c) * 180.0 / std::numbers::pi;
    };
    double fsiSquares = 0, fsiSe = 0, siiSquares = 0, siiSe = 0, dirSquares = 0, dirSe = 0;
    for (int trial = 0; trial < trials; ++trial) {
      auto a = syntheticAngles(n, truth, rq, 700 + std::uint64_t(trial));
      std::mt19937_64 rng(800 + std::uint64_t(trial));
      std::normal_distribution<double> noise(0.0, 0.2);
      for (int t = 0; t < n; ++t) {
        a.sii.current[std::size_t(t)] += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        a.fsi.current[std::size_t(t)] += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      }
      PoseEstimationSettings s;
      const auto f = fixedScaleInterpolation(a.fsi, s);
      const auto g = scaleInvariantInterpolation(a.sii, a.radii, s);
      QVERIFY(f.ok && g.ok);
      fsiSquares += (f.lambda - truth).tail<2>().squaredNorm() / trials;
      fsiSe += f.lambdaCovariance.trace() / trials;
      siiSquares += (g.lambda - truth).tail<2>().squaredNorm() / trials;
      siiSe += g.lambdaCovariance.trace() / trials;
      dirSquares += std::pow(arcDeg(g.lambda), 2) / trials;
      dirSe +=
          std::pow(interpolatedDirectionStdErrorDeg(tri, g.lambda, g.lambdaCovariance), 2) / trials;
    }
    qInfo(
        "lambda: FSI rms error %.4f, standard error %.4f; SII %.4f, %.4f; direction: rms %.3f "
        "deg, standard error %.3f deg",
        std::sqrt(fsiSquares), std::sqrt(fsiSe), std::sqrt(siiSquares), std::sqrt(siiSe),
        std::sqrt(dirSquares), std::sqrt(dirSe));
    const auto calibrated = [](double predicted, double actual) {
      return predicted > 0.6 * actual && predicted < 1.7 * actual;
    };
    QVERIFY(calibrated(std::sqrt(fsiSe), std::sqrt(fsiSquares)));
    QVERIFY(calibrated(std::sqrt(siiSe), std::sqrt(siiSquares)));
    QVERIFY(calibrated(std::sqrt(dirSe), std::sqrt(dirSquares)));
    QVERIFY(std::sqrt(dirSquares) > 0.01);  // the noise moves the direction at all
  }

  void radiusFromTheFeaturesScale() {
    // 200 features of one direction at depths r - z, up to 6 cm nearer than the centre (a
    // camera sees an object's near side), their scale sigma = f R / depth with 5 % noise, on
    // the three reference radii and at the current 247 mm. The per-feature line of 1 / sigma
    // over the radius recovers the radius; the plain ratio r_k sigma_k / sigma on the 180 mm
    // view (every feature at the centre's depth) is the control: off by the depth offsets.
    const std::vector<double> radii{0.18, 0.235, 0.29};
    const double rq = 0.247;
    std::mt19937_64 rng(9);
    std::uniform_real_distribution<double> depth(0.0, 0.06), size(1.0, 4.0);
    std::normal_distribution<double> noise(0.0, 0.05);
    std::vector<ViewImage> refs(3);
    ViewImage current;
    std::vector<std::vector<vision::FeatureMatch>> matches(3);
    std::vector<double> ratio;
    for (int i = 0; i < 200; ++i) {
      const double z = depth(rng), r = 0.002 * size(rng);
      const auto feature = [&](double radius) {
        vision::AugmentedFeature f;
        f.sigma = float(350.0 * r / (radius - z) * (1.0 + noise(rng)));
        return f;
      };
      current.features.features.push_back(feature(rq));
      for (int k = 0; k < 3; ++k) {
        refs[std::size_t(k)].features.features.push_back(feature(radii[std::size_t(k)]));
        matches[std::size_t(k)].push_back({i, i, 0.f, 0.f});
      }
      ratio.push_back(radii[0] * refs[0].features.features.back().sigma /
                      current.features.features.back().sigma);
    }
    const std::vector<const ViewImage*> r{&refs[0], &refs[1], &refs[2]};
    const std::vector<const std::vector<vision::FeatureMatch>*> m{&matches[0], &matches[1],
                                                                  &matches[2]};
    const auto est = scaleRadius(current, r, m, radii);
    std::nth_element(ratio.begin(), ratio.begin() + 100, ratio.end());
    qInfo(
        "radius from scale %.2f mm (standard error %.2f mm, %d features), plain ratio %.2f mm; "
        "true 247 mm",
        1000 * est.radius, 1000 * est.stdError, est.features, 1000 * ratio[100]);
    QVERIFY(est.ok && est.features == 200);
    QVERIFY(std::abs(est.radius - rq) < 3 * est.stdError + 1e-4);
    QVERIFY(est.stdError < 0.003);
    QVERIFY(std::abs(ratio[100] - rq) > 5 * std::abs(est.radius - rq));
    // ORB's scale is its pyramid level's: no estimate from it.
    current.features.kind = vision::ExtractorKind::Orb;
    QVERIFY(!scaleRadius(current, r, m, radii).ok);
    current.features.kind = vision::ExtractorKind::Sift;
    // Fewer than three features matched on every radius: no estimate.
    for (auto& mk : matches) mk.resize(2);
    QVERIFY(!scaleRadius(current, r, m, radii).ok);
  }

  void badInput() {
    std::vector<ReferenceView> two(2);
    for (auto& v : two) v.pose = at(0, 45, 0.2);
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, PoseEstimator(two, labelMatcher()));
    std::vector<ReferenceView> three(3);
    three[0].pose = at(0, 45, 0.2), three[1].pose = at(10, 45, 0.2);
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, PoseEstimator(three, labelMatcher()));  // no pose
    three[2].pose = at(20, 45, 0.2);
    PoseEstimator ok(three, labelMatcher());
    QCOMPARE(int(ok.radii().size()), 1);
    three[2].pose = at(20, 45, 0.25);  // a direction without a view on the other radius
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, PoseEstimator(three, labelMatcher()));
    three[2].pose = Eigen::Isometry3d::Identity();  // at the object's centre
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, PoseEstimator(three, labelMatcher()));
    three[2].pose = at(0, 45, 0.2);  // a duplicate viewpoint
    QVERIFY_THROWS_EXCEPTION(ViewGraphError, PoseEstimator(three, labelMatcher()));
  }
};

QTEST_GUILESS_MAIN(TestViewInterpolation)
#include "test_view_interpolation.moc"
