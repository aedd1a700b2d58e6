#include "servo_reference_store.h"

#include <QBuffer>
#include <QImage>
#include <stdexcept>

#include "image_view.h"
#include "visnav/store/database.h"
#include "visnav/store/feature_codec.h"
#include "visnav/store/view_repository.h"

namespace visnav::ui {

namespace {

std::vector<std::byte> encodePng(const cv::Mat& bgr) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (!imageFromBgr(bgr).save(&buffer, "PNG"))
    throw std::runtime_error("object reference view: the image cannot be encoded as PNG");
  const auto* p = reinterpret_cast<const std::byte*>(bytes.constData());
  return {p, p + bytes.size()};
}

cv::Mat decodePng(const std::vector<std::byte>& bytes, std::int64_t viewId) {
  QImage image;
  if (!image.loadFromData(reinterpret_cast<const uchar*>(bytes.data()), int(bytes.size()), "PNG"))
    throw std::runtime_error("object reference view " + std::to_string(viewId) +
                             ": the stored image is not a readable PNG");
  image = image.convertToFormat(QImage::Format_BGR888);
  cv::Mat m(image.height(), image.width(), CV_8UC3, const_cast<uchar*>(image.constBits()),
            std::size_t(image.bytesPerLine()));
  return m.clone();
}

}  // namespace

std::int64_t storeObjectReference(store::Database& db, const std::string& name,
                                  const ReferenceCapture& c, std::int64_t mapId) {
  if (name.empty()) throw std::invalid_argument("an object reference-view set needs a name");
  if (c.features.empty() || c.features.size() != c.images.size() ||
      c.orbitDeg.size() != c.images.size())
    throw std::invalid_argument("object reference '" + name +
                                "': the capture has no views or inconsistent views");
  constexpr double kRad = 3.14159265358979323846 / 180.0;
  store::ViewRepository views(db);
  auto tx = db.beginTransaction();
  const auto set = views.createObjectSet(mapId, name);
  for (std::size_t i = 0; i < c.images.size(); ++i) {
    store::ViewRecord v;
    v.objectSetId = set;
    v.camera = store::CameraKind::Mono;
    v.pan = c.orbitDeg[i].x() * kRad;
    v.tilt = c.orbitDeg[i].y() * kRad;
    v.intrinsics = {c.camera.fx,
                    c.camera.fy,
                    c.camera.cx,
                    c.camera.cy,
                    c.camera.width,
                    c.camera.height,
                    std::vector<double>(c.camera.distortion.begin(), c.camera.distortion.end())};
    v.imageFormat = store::ImageFormat::Png;
    v.image = encodePng(c.images[i]);
    v.features = store::toFeatureBlob(c.features[i]);
    views.addView(v);
  }
  tx.commit();
  return set;
}

ReferenceCapture loadObjectReference(const store::Database& db, std::int64_t objectSetId) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  store::ViewRepository views(const_cast<store::Database&>(db));
  const auto records = views.viewsOfObjectSet(objectSetId, store::WithImages::Yes);
  if (records.empty())
    throw std::runtime_error("object reference-view set " + std::to_string(objectSetId) +
                             " has no views");
  ReferenceCapture c;
  const auto& k = records.front().intrinsics;
  c.camera.fx = k.fx;
  c.camera.fy = k.fy;
  c.camera.cx = k.cx;
  c.camera.cy = k.cy;
  c.camera.width = k.width;
  c.camera.height = k.height;
  for (const auto& r : records) {  // by view id: the reference was written first
    if (!r.features)
      throw std::runtime_error("object reference view " + std::to_string(r.id) +
                               " has no features");
    c.features.push_back(store::toFeatureSet(*r.features));
    c.images.push_back(decodePng(r.image, r.id));
    c.orbitDeg.emplace_back(r.pan * kDeg, r.tilt * kDeg);
  }
  return c;
}

}  // namespace visnav::ui
