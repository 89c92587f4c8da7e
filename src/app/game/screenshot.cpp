#include "app/game/screenshot.h"

#include <epoxy/gl.h>

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image_write.h>

#include <cstring>

namespace redline {

std::vector<std::uint8_t> readPixels(int width, int height) {
  const auto row = static_cast<std::size_t>(width) * 3;
  std::vector<std::uint8_t> raw(row * static_cast<std::size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, raw.data());
  // OpenGL's rows start at the bottom; a PNG's at the top.
  std::vector<std::uint8_t> out(raw.size());
  for (int y = 0; y < height; ++y) {
    std::memcpy(&out[static_cast<std::size_t>(y) * row], &raw[static_cast<std::size_t>(height - 1 - y) * row], row);
  }
  return out;
}

bool writePng(const std::string& path, int width, int height, const std::vector<std::uint8_t>& rgb) {
  return stbi_write_png(path.c_str(), width, height, 3, rgb.data(), width * 3) != 0;
}

}  // namespace redline
