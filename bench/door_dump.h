#pragma once
// Writes one image of the door set with an error: the image (for the omni: its reconstructed
// views) with the labelled posts and the detections drawn, and a text line listing both.

#include <filesystem>
#include <opencv2/core/mat.hpp>
#include <string>
#include <vector>

#include "door_labels.h"
#include "visnav/navigation/door_detector.h"

namespace visnav::bench {

void dumpDoorImage(const std::filesystem::path& dir, const std::string& base, DoorCamera cam,
                   const cv::Mat& image, const geometry::ParabolicOmniModel& omniModel,
                   const navigation::OmniDoorDetector::Options& omniOptions,
                   const DoorImageLabels& labels,
                   const std::vector<navigation::DoorDetection>& det);

}  // namespace visnav::bench
