#include "visnav/viewgraph/cost_model.h"

#include <algorithm>
#include <cmath>
#include <opencv2/core/persistence.hpp>
#include <opencv2/core/utility.hpp>
#include <opencv2/ml.hpp>

#include "visnav/viewgraph/viewgraph_error.h"

namespace visnav::viewgraph {

struct CostModel::Network {
  cv::Ptr<cv::ml::ANN_MLP> mlp;
};

CostModel::CostModel() = default;
CostModel::~CostModel() = default;

bool CostModel::trained() const {
  return net_ && net_->mlp && net_->mlp->isTrained();
}

CostModel CostModel::train(const std::vector<CostSample>& samples, const ErrorRanges& ranges,
                           const CostModelSettings& s) {
  if (samples.size() < 2)
    throw ViewGraphError("cost model: " + std::to_string(samples.size()) +
                         " training samples (need at least 2)");
  const int width = kErrorInputs + (s.withCriteria ? kCriteriaInputs : 0);
  cv::Mat in(int(samples.size()), width, CV_32F), out(int(samples.size()), 1, CV_32F);
  double scale = 0.0;
  for (const auto& x : samples) scale = std::max(scale, x.iterationsToGo);
  if (!(scale > 0) || !std::isfinite(scale))
    throw ViewGraphError("cost model: the largest iterations-to-go target is " +
                         std::to_string(scale) + " (must be finite and > 0)");
  for (std::size_t k = 0; k < samples.size(); ++k) {
    ControlCriteria c = samples[k].criteria;
    if (!c.valid)
      throw ViewGraphError("cost model: training sample " + std::to_string(k) + " (run " +
                           std::to_string(samples[k].run) + ") has invalid criteria: " + c.reason);
    renormalise(c, ranges);
    const auto v = networkInputs(c, s.withCriteria);
    for (int j = 0; j < width; ++j) {
      if (!std::isfinite(v[j]))
        throw ViewGraphError("cost model: training sample " + std::to_string(k) + " input '" +
                             networkInputNames(s.withCriteria)[j] + "' is not finite");
      in.at<float>(int(k), j) = v[j];
    }
    out.at<float>(int(k), 0) = float(samples[k].iterationsToGo / scale);
  }
  CostModel m;
  m.ranges_ = ranges;
  m.withCriteria_ = s.withCriteria;
  m.scale_ = scale;
  auto mlp = cv::ml::ANN_MLP::create();
  mlp->setLayerSizes(std::vector<int>{width, s.hidden, 1});
  mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
  mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
  mlp->setTermCriteria(
      cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, s.maxEpochs, s.epsilon));
  {
    // RPROP sums the gradients of parallel sample blocks in whatever order the threads finish:
    // one thread for the training makes the same samples give the same model every run.
    struct OneThread {
      int before = cv::getNumThreads();
      OneThread() { cv::setNumThreads(1); }
      ~OneThread() { cv::setNumThreads(before); }
    } oneThread;
    mlp->train(cv::ml::TrainData::create(in, cv::ml::ROW_SAMPLE, out));
  }
  m.net_ = std::make_shared<const Network>(Network{mlp});
  return m;
}

double CostModel::predictInputs(const std::vector<float>& inputs) const {
  if (!trained()) throw ViewGraphError("cost model: predict() on a model that is not trained");
  const int width = kErrorInputs + (withCriteria_ ? kCriteriaInputs : 0);
  if (int(inputs.size()) != width)
    throw ViewGraphError("cost model: " + std::to_string(inputs.size()) + " inputs (the model " +
                         "takes " + std::to_string(width) + ")");
  cv::Mat in(1, width, CV_32F, const_cast<float*>(inputs.data())), out;
  net_->mlp->predict(in, out);
  const double y = double(out.at<float>(0, 0)) * scale_;
  return std::isfinite(y) ? std::max(0.0, y) : scale_;
}

double CostModel::predict(ControlCriteria c) const {
  renormalise(c, ranges_);
  return predictInputs(networkInputs(c, withCriteria_));
}

std::string CostModel::serialize() const {
  if (!trained()) throw ViewGraphError("cost model: serialize() on a model that is not trained");
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
  fs << "visnav_cost_model" << 1;
  fs << "with_criteria" << int(withCriteria_);
  fs << "scale" << scale_;
  fs << "error_ranges" << std::vector<double>(ranges_.max.begin(), ranges_.max.end());
  fs << "network"
     << "{";
  net_->mlp->write(fs);
  fs << "}";
  return fs.releaseAndGetString();
}

CostModel CostModel::deserialize(const std::string& text) {
  cv::FileStorage fs;
  try {
    fs.open(text, cv::FileStorage::READ | cv::FileStorage::MEMORY);
  } catch (const cv::Exception& e) {
    throw ViewGraphError(std::string("cost model: not a stored model (no field ") +
                         "'visnav_cost_model': " + e.what() + ")");
  }
  if (!fs.isOpened() || fs["visnav_cost_model"].empty())
    throw ViewGraphError("cost model: field 'visnav_cost_model' missing (not a stored model)");
  CostModel m;
  m.withCriteria_ = int(fs["with_criteria"]) != 0;
  m.scale_ = double(fs["scale"]);
  if (!(m.scale_ > 0) || !std::isfinite(m.scale_))
    throw ViewGraphError("cost model: field 'scale' is " + std::to_string(m.scale_) +
                         " (must be finite and > 0)");
  std::vector<double> r;
  fs["error_ranges"] >> r;
  if (r.size() != 6)
    throw ViewGraphError("cost model: field 'error_ranges' has " + std::to_string(r.size()) +
                         " values (need 6)");
  std::copy(r.begin(), r.end(), m.ranges_.max.begin());
  const auto mlp = cv::ml::ANN_MLP::create();
  m.net_ = std::make_shared<const Network>(Network{mlp});
  try {
    mlp->read(fs["network"]);
  } catch (const cv::Exception& e) {
    throw ViewGraphError(std::string("cost model: field 'network' is not readable (") + e.what() +
                         ")");
  }
  const cv::Mat layers = m.net_->mlp->getLayerSizes();
  const int width = kErrorInputs + (m.withCriteria_ ? kCriteriaInputs : 0);
  if (!m.trained() || layers.total() < 3 || layers.at<int>(0) != width)
    throw ViewGraphError("cost model: field 'network' does not take " + std::to_string(width) +
                         " inputs");
  return m;
}

}  // namespace visnav::viewgraph
