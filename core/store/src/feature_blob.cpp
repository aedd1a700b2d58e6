// Packing and checking feature blobs (layout: feature_blob.h).

#include "visnav/store/feature_blob.h"

#include <zlib.h>

#include <bit>
#include <cstring>
#include <limits>

#include "visnav/store/store_error.h"

namespace visnav::store {

static_assert(sizeof(float) == 4 && std::numeric_limits<float>::is_iec559);

std::string_view descriptorTypeName(DescriptorType type) {
  return type == DescriptorType::F32 ? "f32" : "u8";
}

DescriptorType descriptorTypeFromName(std::string_view text) {
  if (text == "u8") return DescriptorType::U8;
  if (text == "f32") return DescriptorType::F32;
  throw StoreError("VisNav store: unknown descriptor type \"" + std::string(text) +
                   "\" (expected u8 or f32)");
}

std::size_t descriptorElementSize(DescriptorType type) {
  return type == DescriptorType::F32 ? 4 : 1;
}

std::size_t FeatureBlob::expectedKeypointBytes() const {
  return count < 0 ? 0 : static_cast<std::size_t>(count) * kKeypointBytes;
}

std::size_t FeatureBlob::expectedDescriptorBytes() const {
  if (count < 0 || descriptorCols < 0) return 0;
  return static_cast<std::size_t>(count) * static_cast<std::size_t>(descriptorCols) *
         descriptorElementSize(descriptorType);
}

std::optional<std::string> FeatureBlob::lengthProblem() const {
  if (count < 0) return "negative feature count " + std::to_string(count);
  if (descriptorCols < 0) return "negative descriptor size " + std::to_string(descriptorCols);
  const auto features = std::to_string(count) + " features";
  if (keypoints.size() != expectedKeypointBytes()) {
    return "keypoints: " + std::to_string(keypoints.size()) + " bytes, " + features + " need " +
           std::to_string(expectedKeypointBytes());
  }
  if (descriptors.size() != expectedDescriptorBytes()) {
    return "descriptors: " + std::to_string(descriptors.size()) + " bytes, " + features + " x " +
           std::to_string(descriptorCols) + " " + std::string(descriptorTypeName(descriptorType)) +
           " need " + std::to_string(expectedDescriptorBytes());
  }
  return std::nullopt;
}

std::vector<std::byte> packKeypoints(std::span<const PackedKeypoint> keypoints) {
  std::vector<std::byte> bytes(keypoints.size() * FeatureBlob::kKeypointBytes);
  std::byte* out = bytes.data();
  for (const auto& k : keypoints) {
    for (float f : k) {
      auto bits = std::bit_cast<std::uint32_t>(f);
      if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
      std::memcpy(out, &bits, 4);
      out += 4;
    }
  }
  return bytes;
}

std::vector<PackedKeypoint> unpackKeypoints(std::span<const std::byte> bytes) {
  if (bytes.size() % FeatureBlob::kKeypointBytes != 0) {
    throw StoreError("VisNav store: a keypoint blob of " + std::to_string(bytes.size()) +
                     " bytes is not a whole number of 16-byte keypoints");
  }
  std::vector<PackedKeypoint> out(bytes.size() / FeatureBlob::kKeypointBytes);
  const std::byte* in = bytes.data();
  for (auto& k : out) {
    for (float& f : k) {
      std::uint32_t bits = 0;
      std::memcpy(&bits, in, 4);
      if constexpr (std::endian::native == std::endian::big) bits = __builtin_bswap32(bits);
      f = std::bit_cast<float>(bits);
      in += 4;
    }
  }
  return out;
}

std::uint32_t crc32Of(std::span<const std::byte> bytes) {
  uLong crc = crc32_z(0L, Z_NULL, 0);
  crc = crc32_z(crc, reinterpret_cast<const Bytef*>(bytes.data()), bytes.size());
  return static_cast<std::uint32_t>(crc);
}

}  // namespace visnav::store
