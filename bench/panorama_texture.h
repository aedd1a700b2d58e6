#pragma once
// The panorama of the semi-cylinder scene (sec. 6.4.2: "composed from photos", with a sky band
// above and a ground band below), composed from the texture photos for the renderer's
// sim::Panorama. Deterministic: the same photos give the same image.

#include <filesystem>
#include <string>
#include <vector>

namespace visnav::bench {

struct PanoramaTextureSettings {
  int width = 2048;  ///< px, the renderer's largest texture side
  /// Heights of the wall's bands, top to bottom, as fractions of the image: the sky, the
  /// photos, the ground (they sum to 1).
  double skyFraction = 0.30 / 0.95, photoFraction = 0.42 / 0.95;
  std::vector<std::string> photos = {"poster_astronaut.jpg", "poster_camera.jpg",
                                     "poster_chelsea.jpg", "poster_coffee.jpg",
                                     "poster_rocket.jpg"};
  std::string ground = "floor_gravel.jpg";
  double widthOverHeight = 1.5708 / 0.95;  ///< the wall's arc length over its height
};

/// Writes the panorama as PNG to `out`, from the photos in `textureDir`; std::runtime_error
/// naming the file that is missing or unreadable, or `out` when it cannot be written.
void composePanoramaTexture(const std::filesystem::path& textureDir,
                            const std::filesystem::path& out,
                            const PanoramaTextureSettings& settings = {});

}  // namespace visnav::bench
