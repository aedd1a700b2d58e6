#pragma once
// The composed textures of the rendered scenes of global servoing, from the texture photos; the
// same photos give the same image:
//   the panorama of the semi-cylinder (sec. 6.4.2: "composed from photos", with a sky band
//   above and a ground band below) for the renderer's sim::Panorama;
//   the face atlas of the product box (sec. 6.4.3), six photos for sim::Box::faceAtlas.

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

/// Writes a 3 x 2 atlas of `photos` (six, each scaled to a `cell` px square) as PNG to `out`;
/// errors as composePanoramaTexture.
void composeFaceAtlas(const std::filesystem::path& textureDir, const std::filesystem::path& out,
                      const std::vector<std::string>& photos, int cell = 512);

}  // namespace visnav::bench
