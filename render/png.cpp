#include "render/png.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <mutex>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wunused-but-set-variable"
#include <stb_image.h>
#include <stb_image_write.h>
#pragma GCC diagnostic pop

namespace tinydem::render {

namespace {

void append(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* bytes = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  static std::once_flag settings;
  std::call_once(settings, [] {  // stb keeps these in globals: set once, never changed
    stbi_write_png_compression_level = 5;  // stb's fastest (lower levels are 5); 1% larger than 8, twice as fast
    stbi_write_force_png_filter = 2;       // Up, on every row: about the smallest here, and no search
  });
  std::vector<std::uint8_t> out;
  out.reserve(image.data.size() / 4);
  if (!stbi_write_png_to_func(append, &out, image.width, image.height, image.channels, image.data.data(),
                              image.width * image.channels))
    throw std::runtime_error("PNG encoding failed");
  return out;
}

void write_file_atomically(const std::string& path, const std::vector<std::uint8_t>& bytes) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  auto fail = [&](int error) {
    std::remove(tmp.c_str());
    throw std::runtime_error(path + ": cannot write: " + std::strerror(error));
  };
  std::FILE* file = std::fopen(tmp.c_str(), "wb");
  if (!file) fail(errno);
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size() && std::fflush(file) == 0;
  const int error = errno;
  if (std::fclose(file) != 0 || !written) fail(written ? errno : error);
  if (std::rename(tmp.c_str(), path.c_str()) != 0) fail(errno);
}

Image read_png_rgba(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ImageError(path + ": cannot open: " + std::strerror(errno));
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad()) throw ImageError(path + ": cannot read");
  static const char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 8 || bytes.compare(0, 8, kSignature, 8) != 0) throw ImageError(path + ": not a PNG file");
  int w = 0, h = 0, n = 0;
  stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes.data()),
                                          static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (!pixels) throw ImageError(path + ": broken PNG file (" + stbi_failure_reason() + ")");
  Image img;
  img.width = w;
  img.height = h;
  img.channels = 4;
  img.data.assign(pixels, pixels + 4 * static_cast<std::size_t>(w) * h);
  stbi_image_free(pixels);
  return img;
}

}  // namespace tinydem::render
