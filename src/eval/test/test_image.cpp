#include <gtest/gtest.h>

#include <filesystem>

#include "eval/image.hpp"

namespace eval {
namespace {

Image gradient(int width, int height, std::uint8_t blue) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      image.set(x, y,
                Rgb{static_cast<std::uint8_t>(x * 7), static_cast<std::uint8_t>(y * 5), blue});
    }
  }
  return image;
}

TEST(Image, PngRoundTripIsExact) {
  const Image image = gradient(37, 23, 200);
  const std::string png = encode_png(image);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_EQ(decode_png(png), image);
  const auto path = std::filesystem::temp_directory_path() / "eval_test_image.png";
  write_png(path, image);
  EXPECT_EQ(read_png(path), image);
  std::filesystem::remove(path);
}

TEST(Image, DecodeRejectsWhatIsNotAPng) {
  EXPECT_THROW(decode_png("not a png at all", "x.png"), std::invalid_argument);
  std::string truncated = encode_png(gradient(8, 8, 1));
  truncated.resize(truncated.size() / 2);
  EXPECT_THROW(decode_png(truncated, "half.png"), std::invalid_argument);
  EXPECT_THROW(encode_png(Image()), std::invalid_argument);
}

TEST(Image, KeyframesSpanTheEpisodeEvenly) {
  EXPECT_EQ(keyframe_steps(200, 5), (std::vector<int>{0, 50, 100, 150, 200}));
  EXPECT_EQ(keyframe_steps(10, 1), (std::vector<int>{10}));
  EXPECT_EQ(keyframe_steps(2, 6), (std::vector<int>{0, 1, 2}));  // fewer steps than frames
  for (int last : {1, 7, 99, 199}) {
    for (int count : {2, 3, 6, 8}) {
      const std::vector<int> steps = keyframe_steps(last, count);
      EXPECT_EQ(steps.front(), 0);
      EXPECT_EQ(steps.back(), last);
      EXPECT_EQ(static_cast<int>(steps.size()), std::min(count, last + 1));
      for (std::size_t i = 1; i < steps.size(); ++i) EXPECT_GT(steps[i], steps[i - 1]);
    }
  }
  EXPECT_THROW(keyframe_steps(5, 0), std::invalid_argument);
}

TEST(Image, ContactSheetHoldsTheRequestedFramesInOrder) {
  std::vector<Image> frames;
  for (int i = 0; i < 7; ++i) frames.push_back(gradient(20, 10, static_cast<std::uint8_t>(30 * i)));
  for (int columns : {0, 3}) {
    ContactSheetLayout layout;
    layout.columns = columns;
    layout.gap = 2;
    const Image sheet = contact_sheet(frames, layout);
    const int used_columns = columns == 0 ? 7 : 3, rows = columns == 0 ? 1 : 3;
    EXPECT_EQ(sheet.width, 2 + used_columns * 22);
    EXPECT_EQ(sheet.height, 2 + rows * 12);
    for (int i = 0; i < 7; ++i) {
      int x0 = 0, y0 = 0;
      contact_sheet_tile_origin(i, 7, 20, 10, layout, x0, y0);
      for (int y = 0; y < 10; ++y) {
        for (int x = 0; x < 20; ++x) ASSERT_EQ(sheet.at(x0 + x, y0 + y), frames[i].at(x, y));
      }
      EXPECT_EQ(sheet.at(x0 - 1, y0), layout.background);  // the gap left of every tile
    }
  }
  frames.push_back(gradient(21, 10, 0));
  EXPECT_THROW(contact_sheet(frames), std::invalid_argument);
  EXPECT_THROW(contact_sheet({}), std::invalid_argument);
}

}  // namespace
}  // namespace eval
