#include "frame_source.h"

#include <algorithm>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace visnav::cvcam {
namespace {

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(std::filesystem::path file, double fallbackFps)
      : file_(std::move(file)), fps_(fallbackFps) {
    open();
    const double containerFps = capture_.get(cv::CAP_PROP_FPS);
    if (containerFps > 0 && containerFps < 1000) fps_ = containerFps;
  }
  std::optional<TimedImage> read() override {
    cv::Mat image;
    if (!capture_.read(image) || image.empty()) return std::nullopt;
    TimedImage t;
    t.image = image;
    // The container's presentation time; backends that report none get index / fps.
    const double ms = capture_.get(cv::CAP_PROP_POS_MSEC);
    t.seconds = (ms > 0 || index_ == 0) ? ms / 1000.0 : index_ / fps_;
    if (index_ > 0 && t.seconds <= last_) t.seconds = index_ / fps_;
    last_ = t.seconds;
    t.origin = file_.string() + " frame " + std::to_string(index_++);
    return t;
  }
  void rewind() override {
    open();
    index_ = 0;
    last_ = -1;
  }

 private:
  void open() {
    capture_.release();
    if (!capture_.open(file_.string(), cv::CAP_ANY))
      throw std::runtime_error(file_.string() + ": cannot open as a video (no decoder for it?)");
  }
  std::filesystem::path file_;
  double fps_;
  cv::VideoCapture capture_;
  int index_ = 0;
  double last_ = -1;
};

bool isImageFile(const std::filesystem::path& p) {
  auto ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  for (const char* e : {".png", ".jpg", ".jpeg", ".bmp", ".tif", ".tiff", ".pgm", ".ppm"})
    if (ext == e) return true;
  return false;
}

class ImageFolderSource final : public FrameSource {
 public:
  struct Entry {
    std::filesystem::path file;
    double seconds;
  };
  explicit ImageFolderSource(std::vector<Entry> entries) : entries_(std::move(entries)) {}
  std::optional<TimedImage> read() override {
    if (next_ >= entries_.size()) return std::nullopt;
    const auto& e = entries_[next_++];
    TimedImage t;
    t.image = cv::imread(e.file.string(), cv::IMREAD_UNCHANGED);
    if (t.image.empty()) throw std::runtime_error(e.file.string() + ": cannot decode the image");
    t.seconds = e.seconds;
    t.origin = e.file.string();
    return t;
  }
  void rewind() override { next_ = 0; }

 private:
  std::vector<Entry> entries_;
  std::size_t next_ = 0;
};

std::vector<ImageFolderSource::Entry> readTimestamps(const std::filesystem::path& folder) {
  const auto listFile = folder / "timestamps.txt";
  std::ifstream in(listFile);
  std::vector<ImageFolderSource::Entry> entries;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    double seconds;
    std::string name;
    if (!(fields >> seconds)) {
      if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
      throw std::runtime_error(listFile.string() + ":" + std::to_string(lineNo) +
                               ": expected \"<seconds> <file>\"");
    }
    if (!(fields >> name))
      throw std::runtime_error(listFile.string() + ":" + std::to_string(lineNo) +
                               ": missing the file name");
    const auto file = folder / name;
    if (!std::filesystem::is_regular_file(file))
      throw std::runtime_error(listFile.string() + ":" + std::to_string(lineNo) + ": " + name +
                               ": no such file");
    if (!entries.empty() && seconds <= entries.back().seconds)
      throw std::runtime_error(listFile.string() + ":" + std::to_string(lineNo) +
                               ": timestamps must increase");
    entries.push_back({file, seconds});
  }
  return entries;
}

}  // namespace

std::unique_ptr<FrameSource> openVideoFile(const std::filesystem::path& file, double fallbackFps) {
  return std::make_unique<VideoFileSource>(file, fallbackFps);
}

std::unique_ptr<FrameSource> openImageFolder(const std::filesystem::path& folder, double fps) {
  std::vector<ImageFolderSource::Entry> entries;
  if (std::filesystem::is_regular_file(folder / "timestamps.txt")) {
    entries = readTimestamps(folder);
  } else {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(folder))
      if (e.is_regular_file() && isImageFile(e.path())) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (std::size_t i = 0; i < files.size(); ++i)
      entries.push_back({files[i], static_cast<double>(i) / fps});
  }
  if (entries.empty()) throw std::runtime_error(folder.string() + ": no images in the folder");
  return std::make_unique<ImageFolderSource>(std::move(entries));
}

}  // namespace visnav::cvcam
