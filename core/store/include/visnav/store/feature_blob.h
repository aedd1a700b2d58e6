#pragma once
// The features of one view as the store keeps them: packed, not interpreted.
//
//   keypoints   count x {u, v, phi, sigma}, each an IEEE-754 float32, little-endian, 16 bytes per
//               feature (units as in docs/frames.md: pixels, degrees, pixels)
//   descriptors count x descriptorCols elements of descriptorType, row-major
//
// The features table also keeps a CRC-32 of each blob; a stored blob whose length does not
// match count or whose CRC differs is reported as a FeatureBlobError (store_error.h).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace visnav::store {

/// Element type of a descriptor row: u8 for binary (ORB, AKAZE) or byte-quantised descriptors,
/// f32 for float descriptors (SIFT).
enum class DescriptorType { U8, F32 };

/// "u8", "f32" (features.descriptor_type).
std::string_view descriptorTypeName(DescriptorType type);
DescriptorType descriptorTypeFromName(std::string_view text);
/// Bytes per descriptor element: 1 or 4.
std::size_t descriptorElementSize(DescriptorType type);

struct FeatureBlob {
  static constexpr std::size_t kKeypointBytes = 16;  ///< 4 x float32

  int count = 0;
  std::string extractor;  ///< e.g. "sift", "orb"
  DescriptorType descriptorType = DescriptorType::U8;
  int descriptorCols = 0;  ///< elements per descriptor
  std::vector<std::byte> keypoints;
  std::vector<std::byte> descriptors;

  std::size_t expectedKeypointBytes() const;
  std::size_t expectedDescriptorBytes() const;
  /// What is wrong with the lengths ("keypoints: 320 bytes, 500 features need 8000"), or
  /// nullopt when they match count.
  std::optional<std::string> lengthProblem() const;
  bool operator==(const FeatureBlob&) const = default;
};

/// {u, v, phi, sigma} of one feature.
using PackedKeypoint = std::array<float, 4>;
/// Pack to the little-endian float32 layout above (the vision module converts its features).
std::vector<std::byte> packKeypoints(std::span<const PackedKeypoint> keypoints);
/// Inverse of packKeypoints; StoreError if the length is not a multiple of 16.
std::vector<PackedKeypoint> unpackKeypoints(std::span<const std::byte> bytes);

/// CRC-32 (ISO-HDLC, as zlib and PNG) of `bytes`.
std::uint32_t crc32Of(std::span<const std::byte> bytes);

}  // namespace visnav::store
