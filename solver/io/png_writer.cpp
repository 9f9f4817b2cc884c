#include "solver/io/png_writer.hpp"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "solver/core/error.hpp"

namespace suffosion::io {

void write_png(const std::string& path, const RgbImage& image) {
  std::FILE* fp = std::fopen(path.c_str(), "wb");
  if (!fp) throw IoError(path, std::string("cannot open for writing: ") + std::strerror(errno),
                         "check that the output folder exists and is writable");
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  bool ok = png && info;
  if (ok && setjmp(png_jmpbuf(png))) ok = false;  // libpng reports errors by longjmp
  else if (ok) {
    png_init_io(png, fp);
    // zlib's fastest level: in the paper's scene it halves the time of a frame's three pictures (0.30 to
    // 0.16 s, one after the other) for files 15-40 % larger (0.3-0.8 MB, beside its 19 MB VTK file).
    png_set_compression_level(png, 1);
    png_set_IHDR(png, info, png_uint_32(image.width), png_uint_32(image.height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < image.height; ++y)
      png_write_row(png, image.pixels.data() + std::size_t(y) * std::size_t(image.width) * 3);
    png_write_end(png, nullptr);
  }
  png_destroy_write_struct(&png, &info);
  const bool closed = std::fclose(fp) == 0;
  if (!ok || !closed) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(path, ec)) std::filesystem::remove(path, ec);
    throw IoError(path, "writing the PNG failed", "free disk space or choose another output folder (--out)");
  }
}

RgbImage render_field(const std::vector<float>& values, const std::vector<std::uint8_t>& solid, int nx, int ny,
                      double vmin, double vmax) {
  RgbImage img(nx, ny);
  const double span = vmax > vmin ? vmax - vmin : 1.0;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const std::size_t k = std::size_t(y) * std::size_t(nx) + std::size_t(x);
      const int row = ny - 1 - y;  // picture rows run downwards
      if (!solid.empty() && solid[k])
        img.set(x, row, {150, 150, 150});
      else
        img.set(x, row, viridis((values[k] - vmin) / span));
    }
  return img;
}

}  // namespace suffosion::io
