#pragma once
// Internal: the only place the store looks into images. It checks the signature of encoded
// bytes and encodes raw pixels to PNG (OpenCV imgcodecs, linked privately: the store's public
// headers stay free of OpenCV).

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "visnav/store/view_records.h"
#include "visnav/store/waypoint_capture.h"

namespace visnav::store::detail {

/// What is wrong with `bytes` for `format` (empty for None, PNG / JPEG signature otherwise),
/// or nullopt.
std::optional<std::string> imageProblem(ImageFormat format, std::span<const std::byte> bytes);

/// What is wrong with a raw image (size, pixel count), or nullopt.
std::optional<std::string> rawImageProblem(const RawImage& image);

/// Lossless PNG of `image` (checked with rawImageProblem first). Compression level 1: the
/// encoding runs on the writer thread per capture, and level 1 keeps it to a few milliseconds
/// per 640x480 image at a size close to the default level's. Throws StoreError on failure.
std::vector<std::byte> encodePng(const RawImage& image);

}  // namespace visnav::store::detail
