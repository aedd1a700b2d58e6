#pragma once
// Conversion between the vision module's FeatureSet and the store's packed FeatureBlob
// (feature_blob.h): u, v, phi, sigma as float32 and the descriptor matrix row by row. SIFT
// descriptors stay float32 (DescriptorType::F32); ORB and AKAZE are bytes (U8). The round trip
// is exact for everything the blob keeps; response and octave are not stored.

#include "visnav/store/feature_blob.h"
#include "visnav/vision/augmented_feature.h"

namespace visnav::store {

FeatureBlob toFeatureBlob(const vision::FeatureSet& features);

/// StoreError naming the field when the blob's lengths do not match its count, its extractor is
/// unknown, or its descriptor type does not fit the extractor (f32 for sift, u8 otherwise).
vision::FeatureSet toFeatureSet(const FeatureBlob& blob);

}  // namespace visnav::store
