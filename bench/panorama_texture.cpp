#include "panorama_texture.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace visnav::bench {

namespace {

cv::Mat readPhoto(const std::filesystem::path& file) {
  cv::Mat image = cv::imread(file.string(), cv::IMREAD_COLOR);
  if (image.empty()) throw std::runtime_error(file.string() + ": missing or not an image");
  return image;
}

}  // namespace

void composePanoramaTexture(const std::filesystem::path& textureDir,
                            const std::filesystem::path& out,
                            const PanoramaTextureSettings& settings) {
  const int width = settings.width;
  const int height = int(std::lround(width / settings.widthOverHeight));
  const int skyRows = int(std::lround(settings.skyFraction * height));
  const int photoRows = int(std::lround(settings.photoFraction * height));
  const int groundRows = height - skyRows - photoRows;
  cv::Mat panorama(height, width, CV_8UC3);
  // The sky: a smooth gradient, deep blue at the top to pale at the horizon (next to no
  // features, as the thesis's sky band).
  for (int r = 0; r < skyRows; ++r) {
    const double t = double(r) / std::max(1, skyRows - 1);
    panorama.row(r).setTo(cv::Scalar(200 + 40 * t, 140 + 80 * t, 70 + 140 * t));  // BGR
  }
  // The photos side by side at the band's height, repeated until the band is full.
  cv::Mat band(photoRows, width, CV_8UC3);
  for (int x = 0, k = 0; x < width; ++k) {
    const cv::Mat photo =
        readPhoto(textureDir / settings.photos[std::size_t(k) % settings.photos.size()]);
    cv::Mat scaled;
    cv::resize(photo, scaled,
               cv::Size(std::max(1, int(std::lround(photo.cols * double(photoRows) / photo.rows))),
                        photoRows),
               0, 0, cv::INTER_AREA);
    const int take = std::min(scaled.cols, width - x);
    scaled.colRange(0, take).copyTo(band.colRange(x, x + take));
    x += take;
  }
  band.copyTo(panorama.rowRange(skyRows, skyRows + photoRows));
  // The ground: the floor photo tiled and blurred, sparser in features than the photos.
  const cv::Mat groundPhoto = readPhoto(textureDir / settings.ground);
  cv::Mat ground(groundRows, width, CV_8UC3);
  for (int y = 0; y < groundRows; y += groundPhoto.rows)
    for (int x = 0; x < width; x += groundPhoto.cols) {
      const int h = std::min(groundPhoto.rows, groundRows - y),
                w = std::min(groundPhoto.cols, width - x);
      groundPhoto(cv::Rect(0, 0, w, h)).copyTo(ground(cv::Rect(x, y, w, h)));
    }
  cv::GaussianBlur(ground, ground, cv::Size(0, 0), 2.5);
  ground.copyTo(panorama.rowRange(skyRows + photoRows, height));
  if (!cv::imwrite(out.string(), panorama))
    throw std::runtime_error(out.string() + ": cannot write the panorama");
}

void composeFaceAtlas(const std::filesystem::path& textureDir, const std::filesystem::path& out,
                      const std::vector<std::string>& photos, int cell) {
  if (photos.size() != 6) throw std::runtime_error("a face atlas takes six photos");
  cv::Mat atlas(2 * cell, 3 * cell, CV_8UC3);
  for (std::size_t k = 0; k < 6; ++k) {
    cv::Mat scaled;
    cv::resize(readPhoto(textureDir / photos[k]), scaled, cv::Size(cell, cell), 0, 0,
               cv::INTER_AREA);
    scaled.copyTo(atlas(cv::Rect(int(k % 3) * cell, int(k / 3) * cell, cell, cell)));
  }
  if (!cv::imwrite(out.string(), atlas))
    throw std::runtime_error(out.string() + ": cannot write the face atlas");
}

}  // namespace visnav::bench
