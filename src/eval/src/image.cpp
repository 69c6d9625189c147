#include "eval/image.hpp"

#include <png.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "eval/atomic_file.hpp"

namespace eval {

Image::Image(int w, int h, Rgb fill) : width(w), height(h) {
  if (w < 0 || h < 0) {
    throw std::invalid_argument("Image: size must be >= 0 (got " + std::to_string(w) + " x " +
                                std::to_string(h) + ")");
  }
  rgb.resize(static_cast<std::size_t>(w) * h * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = fill.r;
    rgb[i + 1] = fill.g;
    rgb[i + 2] = fill.b;
  }
}

Rgb Image::at(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  return Rgb{rgb[i], rgb[i + 1], rgb[i + 2]};
}

void Image::set(int x, int y, Rgb colour) {
  const std::size_t i = (static_cast<std::size_t>(y) * width + x) * 3;
  rgb[i] = colour.r;
  rgb[i + 1] = colour.g;
  rgb[i + 2] = colour.b;
}

namespace {

// libpng reports errors through longjmp by default; these turn them into exceptions-by-flag.
struct PngError {
  std::string message;
};

void on_png_error(png_structp png, png_const_charp message) {
  static_cast<PngError*>(png_get_error_ptr(png))->message = message;
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

void append_bytes(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))
      ->append(reinterpret_cast<const char*>(data), length);
}

void flush_nothing(png_structp) {}

struct ReadCursor {
  const std::string* bytes;
  std::size_t at;
};

void read_bytes(png_structp png, png_bytep data, png_size_t length) {
  auto* cursor = static_cast<ReadCursor*>(png_get_io_ptr(png));
  if (cursor->at + length > cursor->bytes->size()) png_error(png, "truncated file");
  std::memcpy(data, cursor->bytes->data() + cursor->at, length);
  cursor->at += length;
}

}  // namespace

std::string encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0) {
    throw std::invalid_argument("encode_png: empty image");
  }
  PngError error;
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    throw std::runtime_error("encode_png: out of memory");
  }
  std::string out;
  std::vector<png_bytep> rows(image.height);
  for (int y = 0; y < image.height; ++y) {
    rows[y] =
        const_cast<png_bytep>(image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3);
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    throw std::runtime_error("encode_png: " + error.message);
  }
  png_set_write_fn(png, &out, append_bytes, flush_nothing);
  png_set_IHDR(png, info, image.width, image.height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 6);
  png_set_rows(png, info, rows.data());
  png_write_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
  png_destroy_write_struct(&png, &info);
  return out;
}

Image decode_png(const std::string& bytes, const std::string& source) {
  if (bytes.size() < 8 || png_sig_cmp(reinterpret_cast<png_const_bytep>(bytes.data()), 0, 8)) {
    throw std::invalid_argument(source + ": not a PNG file");
  }
  PngError error;
  png_structp png =
      png_create_read_struct(PNG_LIBPNG_VER_STRING, &error, on_png_error, on_png_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_read_struct(&png, nullptr, nullptr);
    throw std::runtime_error("decode_png: out of memory");
  }
  ReadCursor cursor{&bytes, 0};
  Image image;
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::invalid_argument(source + ": " + error.message);
  }
  png_set_read_fn(png, &cursor, read_bytes);
  png_read_png(png, info, PNG_TRANSFORM_STRIP_16 | PNG_TRANSFORM_PACKING | PNG_TRANSFORM_EXPAND,
               nullptr);
  const int width = static_cast<int>(png_get_image_width(png, info));
  const int height = static_cast<int>(png_get_image_height(png, info));
  const int channels = png_get_channels(png, info);
  const int colour_type = png_get_color_type(png, info);
  if ((colour_type & PNG_COLOR_MASK_COLOR) == 0 || channels < 3) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::invalid_argument(source + ": expected an RGB or RGBA PNG");
  }
  image = Image(width, height);
  png_bytepp rows = png_get_rows(png, info);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const png_bytep p = rows[y] + x * channels;
      image.set(x, y, Rgb{p[0], p[1], p[2]});
    }
  }
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

void write_png(const std::filesystem::path& path, const Image& image) {
  write_file_atomically(path, encode_png(image));
}

Image read_png(const std::filesystem::path& path) {
  return decode_png(read_whole_file(path), path.string());
}

std::vector<int> keyframe_steps(int last, int count) {
  if (count < 1 || last < 0) {
    throw std::invalid_argument("keyframe_steps: need count >= 1 and last >= 0 (got count " +
                                std::to_string(count) + ", last " + std::to_string(last) + ")");
  }
  if (count == 1) return {last};
  std::vector<int> steps;
  for (int i = 0; i < count; ++i) {
    const int step =
        static_cast<int>((static_cast<long long>(last) * i + (count - 1) / 2) / (count - 1));
    if (steps.empty() || step != steps.back()) steps.push_back(step);
  }
  return steps;
}

void contact_sheet_tile_origin(int index, int frame_count, int frame_width, int frame_height,
                               const ContactSheetLayout& layout, int& x, int& y) {
  const int columns = layout.columns > 0 ? std::min(layout.columns, frame_count) : frame_count;
  x = layout.gap + (index % columns) * (frame_width + layout.gap);
  y = layout.gap + (index / columns) * (frame_height + layout.gap);
}

Image contact_sheet(const std::vector<Image>& frames, const ContactSheetLayout& layout) {
  if (frames.empty()) throw std::invalid_argument("contact_sheet: no frames");
  if (layout.gap < 0 || layout.columns < 0) {
    throw std::invalid_argument("contact_sheet: gap and columns must be >= 0");
  }
  const int w = frames[0].width, h = frames[0].height;
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].width != w || frames[i].height != h) {
      throw std::invalid_argument("contact_sheet: frame " + std::to_string(i) + " is " +
                                  std::to_string(frames[i].width) + " x " +
                                  std::to_string(frames[i].height) + ", expected " +
                                  std::to_string(w) + " x " + std::to_string(h));
    }
  }
  const int count = static_cast<int>(frames.size());
  const int columns = layout.columns > 0 ? std::min(layout.columns, count) : count;
  const int rows = (count + columns - 1) / columns;
  Image sheet(layout.gap + columns * (w + layout.gap), layout.gap + rows * (h + layout.gap),
              layout.background);
  for (int i = 0; i < count; ++i) {
    int x0 = 0, y0 = 0;
    contact_sheet_tile_origin(i, count, w, h, layout, x0, y0);
    for (int y = 0; y < h; ++y) {
      std::memcpy(sheet.rgb.data() + (static_cast<std::size_t>(y0 + y) * sheet.width + x0) * 3,
                  frames[i].rgb.data() + static_cast<std::size_t>(y) * w * 3,
                  static_cast<std::size_t>(w) * 3);
    }
  }
  return sheet;
}

}  // namespace eval
