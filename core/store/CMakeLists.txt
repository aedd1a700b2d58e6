file(GLOB _src CONFIGURE_DEPENDS src/*.cpp)
find_package(ZLIB REQUIRED)
# vision: FeatureSet <-> FeatureBlob (feature_codec.h).
# OpenCV imgcodecs encodes raw images to PNG on the writer thread (src/image_codec.cpp); it stays
# PRIVATE so the store's headers and its users see no OpenCV. zlib: CRC-32 of feature blobs.
visnav_core_module(store SOURCES ${_src} PUBLIC_DEPS visnav::vision SQLite::SQLite3 Threads::Threads
                   PRIVATE_DEPS opencv_core opencv_imgproc opencv_imgcodecs ZLIB::ZLIB
                   nlohmann_json::nlohmann_json)
# Written into meta.created_by of every new database.
target_compile_definitions(visnav_store PRIVATE VISNAV_STORE_VERSION="${PROJECT_VERSION}")
