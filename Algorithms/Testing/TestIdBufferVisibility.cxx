#include "IdBufferVisibility.h"

#include <gtest/gtest.h>

#include <vector>

namespace lps
{
namespace
{

/// An 8×8 image whose every pixel shows triangle `id` (−1: background).
std::vector<unsigned char> image(int size, std::int64_t id)
{
  std::vector<unsigned char> rgb(3 * static_cast<std::size_t>(size) * size);
  const std::int64_t code = id + 1;
  for (std::size_t p = 0; p < rgb.size(); p += 3)
  {
    rgb[p] = static_cast<unsigned char>(code & 0xff);
    rgb[p + 1] = static_cast<unsigned char>((code >> 8) & 0xff);
    rgb[p + 2] = static_cast<unsigned char>((code >> 16) & 0xff);
  }
  return rgb;
}

void setPixel(std::vector<unsigned char>& rgb, int size, int x, int y, std::int64_t id)
{
  unsigned char* p = rgb.data() + 3 * (static_cast<std::size_t>(y) * size + x);
  const std::int64_t code = id + 1;
  p[0] = static_cast<unsigned char>(code & 0xff);
  p[1] = static_cast<unsigned char>((code >> 8) & 0xff);
  p[2] = static_cast<unsigned char>((code >> 16) & 0xff);
}

// The identity projection: x, y in [−1, 1] map straight onto the image, w = 1.
constexpr double Identity[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1 };

TEST(IdBufferVisibility, AVertexIsSeenThroughATriangleOfItsOwnWithinOnePixel)
{
  const int size = 8;
  Points positions(4, 3);
  // Pixel centres: x = −1 + (2i + 1) / 8. Vertex 0 projects into pixel (1, 1), vertex 1 into (6, 6).
  positions << -0.7, -0.7, 0, 0.6, 0.6, 0, -0.7, 0.6, 0, 5.0, 5.0, 0;      // vertex 3 is outside the image
  const std::vector<std::int32_t> corners = { 0, 2, 3, 1, 2, 3, 2, 3, 3 }; // triangles 0, 1, 2
  const std::vector<std::int32_t> canonical = { 0, 1, 2, 3 };
  std::vector<unsigned char> rgb = image(size, -1);
  setPixel(rgb, size, 2, 2, 0); // triangle 0 one pixel off vertex 0's pixel, diagonally
  setPixel(rgb, size, 6, 4, 1); // triangle 1 two pixels below vertex 1: outside its 3×3 window
  const auto visible = idBufferVisibility(rgb.data(), size, Identity, positions, corners, canonical, 4);
  // Vertex 2 is a corner of triangle 0 too, but projects into pixel (1, 6), far from the pixel that shows it.
  EXPECT_EQ(visible, (std::vector<unsigned char>{ 1, 0, 0, 0 }));
}

TEST(IdBufferVisibility, CopiesAtOnePositionShareTheirCanonicalVertex)
{
  const int size = 8;
  Points positions(2, 3);
  positions << 0.1, 0.1, 0, 0.1, 0.1, 0; // vertex 1 a copy of vertex 0
  const std::vector<std::int32_t> corners = { 0, 0, 0 };
  const auto rgb = image(size, 0);
  EXPECT_EQ(idBufferVisibility(rgb.data(), size, Identity, positions, corners, { 0, 0 }, 2),
    (std::vector<unsigned char>{ 1, 1 }));
  EXPECT_EQ(idBufferVisibility(rgb.data(), size, Identity, positions, corners, { 0, 1 }, 2),
    (std::vector<unsigned char>{ 1, 0 }))
    << "without the canonical map only the corner itself is seen";
  EXPECT_EQ(idBufferVisibility(rgb.data(), size, Identity, positions, corners, { 0, 0 }, 1),
    (std::vector<unsigned char>{ 1, 0 }))
    << "vertices from count on are not tested";
}

TEST(IdBufferVisibility, BackgroundAndPointsBehindTheEyeAreNotSeen)
{
  const int size = 8;
  Points positions(1, 3);
  positions << 0.1, 0.1, 0;
  const std::vector<std::int32_t> corners = { 0, 0, 0 };
  EXPECT_EQ(idBufferVisibility(image(size, -1).data(), size, Identity, positions, corners, { 0 }, 1)[0], 0);
  double behind[16] = { 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, -1 }; // w = −1
  EXPECT_EQ(idBufferVisibility(image(size, 0).data(), size, behind, positions, corners, { 0 }, 1)[0], 0);
  EXPECT_EQ(idBufferVisibility(image(size, 5).data(), size, Identity, positions, corners, { 0 }, 1)[0], 0)
    << "a pixel naming no triangle of the mesh";
}

} // namespace
} // namespace lps
