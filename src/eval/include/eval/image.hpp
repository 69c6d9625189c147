#pragma once
// 8-bit RGB images, PNG files (libpng) and contact sheets: keyframes of an episode side by side,
// like the paper's Figure 2.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace eval {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb& o) const { return r == o.r && g == o.g && b == o.b; }
  bool operator!=(const Rgb& o) const { return !(*this == o); }
};

/// Row-major RGB, top row first.
struct Image {
  Image() = default;
  Image(int width, int height, Rgb fill = {});
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // (height * width * 3)

  Rgb at(int x, int y) const;
  void set(int x, int y, Rgb colour);
  bool operator==(const Image& o) const {
    return width == o.width && height == o.height && rgb == o.rgb;
  }
};

/// The PNG encoding of `image` (8-bit RGB, no interlace). Throws std::invalid_argument for an
/// empty image.
std::string encode_png(const Image& image);
/// Decodes an 8-bit RGB or RGBA PNG (alpha dropped); throws std::invalid_argument naming
/// `source` if it is not one.
Image decode_png(const std::string& bytes, const std::string& source = "png");
/// Writes a PNG atomically (temporary sibling, then rename).
void write_png(const std::filesystem::path& path, const Image& image);
Image read_png(const std::filesystem::path& path);

/// `count` steps of 0 .. last spread evenly, first and last included (count >= 1, last >= 0;
/// fewer when there are fewer steps than count).
std::vector<int> keyframe_steps(int last, int count);

struct ContactSheetLayout {
  int columns = 0;  // 0: every frame in one row
  int gap = 4;      // px between tiles and around the sheet
  Rgb background{255, 255, 255};
};

/// The frames (all of one size) as tiles, left to right then top to bottom. Throws
/// std::invalid_argument for no frames or frames of different sizes.
Image contact_sheet(const std::vector<Image>& frames, const ContactSheetLayout& layout = {});
/// The top-left pixel of tile `index` in a sheet of `frame_width` x `frame_height` frames.
void contact_sheet_tile_origin(int index, int frame_count, int frame_width, int frame_height,
                               const ContactSheetLayout& layout, int& x, int& y);

}  // namespace eval
