// shellseg-render: draws a part's tessellation coloured by recognized face type (or by its
// generator label) into a PNG, four orthographic views in the frame the recognizer used
// (mold opening direction up): two from above (the inner side) and two from below (the
// outer side). Face borders are drawn dark. Real parts have no labels, so looking is how
// their results are judged (issue 3); this makes looking cheap.
#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <iterator>
#include <limits>
#include <set>

#include "absl/flags/flag.h"
#include "absl/flags/parse.h"
#include "absl/strings/numbers.h"
#include "absl/strings/str_format.h"
#include "core/model.h"
#include "core/opening_direction.h"
#include "core/recognition.h"
#include "core/step_loader.h"
#include "tests/eval/part_source.h"
#include "tests/gen/generator.h"

ABSL_FLAG(std::string, family, "open_box", "generator family");
ABSL_FLAG(int, variant, 0, "variant");
ABSL_FLAG(uint32_t, seed, 1, "seed");
ABSL_FLAG(std::string, step, "", "a STEP file to draw instead of a generated part");
ABSL_FLAG(int, solid, 0, "with --step: which solid");
ABSL_FLAG(std::string, out, "/tmp/shellseg-render.png", "PNG to write");
ABSL_FLAG(int, size, 520, "pixels per view (square)");
ABSL_FLAG(bool, labels, false, "colour by the generator's label (first accepted type)");
ABSL_FLAG(bool, wrong, false, "with a generated part: grey out faces whose type is right");
ABSL_FLAG(bool, side, false,
          "colour by side instead: inner light blue, outer green, through-hole grey; parting "
          "line faces yellow");
ABSL_FLAG(std::vector<std::string>, highlight, {}, "face indices drawn white");

namespace {

using shellseg::FaceType;
using Rgb = std::array<float, 3>;

// One colour per FaceType (order of face_type.h); printed as a legend on stdout.
constexpr std::array<Rgb, shellseg::kFaceTypeCount + 1> kPalette{{
    {0.95f, 0.85f, 0.10f},  // TRANSITION: yellow
    {0.45f, 0.70f, 1.00f},  // INNER_WALL: light blue
    {0.10f, 0.85f, 0.85f},  // INNER_STEP_WALL: cyan
    {0.15f, 0.25f, 0.90f},  // INNER_BOTTOM: blue
    {0.85f, 0.25f, 0.85f},  // INNER_PROTRUSION: magenta
    {0.40f, 0.85f, 0.35f},  // OUTER_WALL: green
    {0.10f, 0.50f, 0.15f},  // OUTER_BOTTOM: dark green
    {1.00f, 0.55f, 0.10f},  // FLANGE: orange
    {0.90f, 0.15f, 0.15f},  // OUTER_PROTRUSION: red
    {0.50f, 0.50f, 0.50f},  // THROUGH_HOLE: grey
    {0.85f, 0.85f, 0.85f},  // right face in --wrong mode: pale
}};
constexpr const char* kPaletteNames[] = {
    "yellow", "light blue", "cyan", "blue", "magenta", "green", "dark green", "orange", "red",
    "grey"};

struct View {
  double azimuth_deg, elevation_deg;
};

// Orthographic camera basis: `forward` looks at the part from azimuth/elevation.
struct Camera {
  shellseg::Vec3 right, up, forward;
};

Camera MakeCamera(const View& v) {
  const double a = v.azimuth_deg * M_PI / 180, e = v.elevation_deg * M_PI / 180;
  shellseg::Vec3 eye{std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)};
  shellseg::Vec3 forward{-eye.x, -eye.y, -eye.z};
  shellseg::Vec3 world_up{0, 0, 1};
  shellseg::Vec3 right{forward.y * world_up.z - forward.z * world_up.y,
                       forward.z * world_up.x - forward.x * world_up.z,
                       forward.x * world_up.y - forward.y * world_up.x};
  const double rl = std::sqrt(right.x * right.x + right.y * right.y + right.z * right.z);
  right = {right.x / rl, right.y / rl, right.z / rl};
  shellseg::Vec3 up{right.y * forward.z - right.z * forward.y,
                    right.z * forward.x - right.x * forward.z,
                    right.x * forward.y - right.y * forward.x};
  return {right, up, forward};
}

double Dot(const shellseg::Vec3& a, const shellseg::Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// Rasterizes the mesh into one square panel of `image` (RGB floats, row-major, `stride`
// pixels wide) at (ox, oy), with a z-buffer and per-pixel face ids for the border pass.
void DrawPanel(const shellseg::Mesh& mesh, const std::vector<Rgb>& face_colour,
               const Camera& cam, int size, int ox, int oy, int stride,
               std::vector<Rgb>& image) {
  const size_t nv = mesh.positions.size() / 3;
  std::vector<double> sx(nv), sy(nv), sz(nv);
  double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
  for (size_t i = 0; i < nv; ++i) {
    shellseg::Vec3 p{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]};
    sx[i] = Dot(p, cam.right);
    sy[i] = Dot(p, cam.up);
    sz[i] = Dot(p, cam.forward);
    minx = std::min(minx, sx[i]);
    maxx = std::max(maxx, sx[i]);
    miny = std::min(miny, sy[i]);
    maxy = std::max(maxy, sy[i]);
  }
  const double scale = 0.92 * size / std::max({maxx - minx, maxy - miny, 1e-9});
  const double cx = 0.5 * (minx + maxx), cy = 0.5 * (miny + maxy);
  for (size_t i = 0; i < nv; ++i) {
    sx[i] = 0.5 * size + (sx[i] - cx) * scale;
    sy[i] = 0.5 * size - (sy[i] - cy) * scale;
  }
  std::vector<double> depth(static_cast<size_t>(size) * size,
                            std::numeric_limits<double>::infinity());
  std::vector<int> id(static_cast<size_t>(size) * size, -1);
  std::vector<float> shade(static_cast<size_t>(size) * size, 0);
  const shellseg::Vec3 light{-0.3 * cam.right.x + 0.5 * cam.up.x - cam.forward.x,
                             -0.3 * cam.right.y + 0.5 * cam.up.y - cam.forward.y,
                             -0.3 * cam.right.z + 0.5 * cam.up.z - cam.forward.z};
  const double ll = std::sqrt(Dot(light, light));
  for (size_t t = 0; t < mesh.TriangleCount(); ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1],
                   c = mesh.indices[3 * t + 2];
    auto P = [&](uint32_t k) {
      return shellseg::Vec3{mesh.positions[3 * k], mesh.positions[3 * k + 1],
                            mesh.positions[3 * k + 2]};
    };
    const shellseg::Vec3 pa = P(a), pb = P(b), pc = P(c);
    const shellseg::Vec3 u{pb.x - pa.x, pb.y - pa.y, pb.z - pa.z};
    const shellseg::Vec3 w{pc.x - pa.x, pc.y - pa.y, pc.z - pa.z};
    shellseg::Vec3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
    const double nl = std::sqrt(Dot(n, n));
    if (nl <= 0) continue;
    const float lambert =
        static_cast<float>(0.35 + 0.65 * std::fabs(Dot(n, light)) / (nl * ll));
    const double area = (sx[b] - sx[a]) * (sy[c] - sy[a]) - (sx[c] - sx[a]) * (sy[b] - sy[a]);
    if (std::fabs(area) < 1e-12) continue;
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({sx[a], sx[b], sx[c]}))));
    const int x1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({sx[a], sx[b], sx[c]}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({sy[a], sy[b], sy[c]}))));
    const int y1 = std::min(size - 1, static_cast<int>(std::ceil(std::max({sy[a], sy[b], sy[c]}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const double px = x + 0.5, py = y + 0.5;
        const double l0 = ((sx[b] - px) * (sy[c] - py) - (sx[c] - px) * (sy[b] - py)) / area;
        const double l1 = ((sx[c] - px) * (sy[a] - py) - (sx[a] - px) * (sy[c] - py)) / area;
        const double l2 = 1 - l0 - l1;
        if (l0 < 0 || l1 < 0 || l2 < 0) continue;
        const double z = l0 * sz[a] + l1 * sz[b] + l2 * sz[c];
        const size_t k = static_cast<size_t>(y) * size + x;
        if (z >= depth[k]) continue;
        depth[k] = z;
        id[k] = mesh.triangle_face[t];
        shade[k] = lambert;
      }
    }
  }
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const size_t k = static_cast<size_t>(y) * size + x;
      Rgb& px = image[static_cast<size_t>(oy + y) * stride + ox + x];
      if (id[k] < 0) {
        px = {1, 1, 1};
        continue;
      }
      const bool border = (x + 1 < size && id[k + 1] != id[k] && id[k + 1] >= 0) ||
                          (y + 1 < size && id[k + size] != id[k] && id[k + size] >= 0);
      const Rgb& c = face_colour[id[k]];
      const float s = border ? 0.15f : shade[k];
      px = {c[0] * s, c[1] * s, c[2] * s};
    }
  }
}

bool WritePng(const std::string& path, int width, int height, const std::vector<Rgb>& image) {
  FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  if (png == nullptr || info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    std::fclose(f);
    return false;
  }
  png_init_io(png, f);
  png_set_IHDR(png, info, width, height, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  std::vector<png_byte> row(3 * static_cast<size_t>(width));
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < 3; ++c) {
        const float v = image[static_cast<size_t>(y) * width + x][c];
        row[3 * x + c] = static_cast<png_byte>(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
      }
    }
    png_write_row(png, row.data());
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  std::fclose(f);
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace shellseg;
  absl::ParseCommandLine(argc, argv);
  Params params;
  gen::LabeledPart labeled;
  const bool from_step = !absl::GetFlag(FLAGS_step).empty();
  auto loaded = eval::LoadToolPart(absl::GetFlag(FLAGS_step), absl::GetFlag(FLAGS_solid),
                                   absl::GetFlag(FLAGS_family), absl::GetFlag(FLAGS_variant),
                                   absl::GetFlag(FLAGS_seed));
  if (!loaded.ok()) {
    std::cerr << loaded.status() << "\n";
    return 1;
  }
  labeled = std::move(*loaded);
  if ((absl::GetFlag(FLAGS_labels) || absl::GetFlag(FLAGS_wrong)) && from_step) {
    std::cerr << "--labels / --wrong need a generated part\n";
    return 1;
  }
  auto result = Recognize(labeled.part, params);
  if (!result.ok()) {
    std::cerr << result.status() << "\n";
    return 1;
  }
  // The model in the recognizer's frame (opening direction up), for the drawing only.
  auto oriented = BuildOrientedModel(labeled.part.shape, params);
  if (!oriented.ok()) {
    std::cerr << oriented.status() << "\n";
    return 1;
  }
  const Model& model = *oriented->model;
  std::vector<Rgb> colour(model.FaceCount());
  for (int f = 0; f < model.FaceCount(); ++f) {
    const FaceType got = result->faces[f].type;
    FaceType shown = got;
    if (absl::GetFlag(FLAGS_labels)) shown = labeled.faces[f].accepted.front();
    colour[f] = kPalette[static_cast<int>(shown)];
    if (absl::GetFlag(FLAGS_wrong)) {
      const auto& acc = labeled.faces[f].accepted;
      if (std::find(acc.begin(), acc.end(), got) != acc.end()) colour[f] = kPalette.back();
    }
  }
  if (absl::GetFlag(FLAGS_side)) {
    std::vector<bool> on_parting_line(model.FaceCount(), false);
    for (int e : result->parting_line) {
      for (int f : {model.edge(e).face0, model.edge(e).face1}) {
        if (f >= 0) on_parting_line[f] = true;
      }
    }
    for (int f = 0; f < model.FaceCount(); ++f) {
      const Side side = result->faces[f].side;
      colour[f] = side == Side::kInner   ? kPalette[static_cast<int>(FaceType::kInnerWall)]
                  : side == Side::kOuter ? kPalette[static_cast<int>(FaceType::kOuterWall)]
                                         : kPalette[static_cast<int>(FaceType::kThroughHole)];
      if (on_parting_line[f]) colour[f] = kPalette[static_cast<int>(FaceType::kTransition)];
    }
  }
  for (const std::string& s : absl::GetFlag(FLAGS_highlight)) {
    int f = -1;
    if (absl::SimpleAtoi(s, &f) && f >= 0 && f < model.FaceCount()) colour[f] = {1, 1, 1};
  }
  const int size = std::clamp(absl::GetFlag(FLAGS_size), 64, 4096);
  const std::array<View, 4> views{{{-60, 35}, {120, 35}, {-60, -35}, {120, -35}}};
  std::vector<Rgb> image(static_cast<size_t>(4) * size * size, Rgb{1, 1, 1});
  for (int v = 0; v < 4; ++v) {
    DrawPanel(model.mesh(), colour, MakeCamera(views[v]), size, (v % 2) * size, (v / 2) * size,
              2 * size, image);
  }
  if (!WritePng(absl::GetFlag(FLAGS_out), 2 * size, 2 * size, image)) {
    std::cerr << "cannot write " << absl::GetFlag(FLAGS_out) << "\n";
    return 1;
  }
  std::cout << absl::StrFormat("wrote %s: top row from above (inner side), bottom row from "
                               "below; opening direction (%.2f %.2f %.2f)\n",
                               absl::GetFlag(FLAGS_out), result->opening_direction.x,
                               result->opening_direction.y, result->opening_direction.z);
  const auto counts = result->CountsByType();
  for (int t = 0; t < kFaceTypeCount; ++t) {
    std::cout << absl::StrFormat("  %-11s %-17s %d\n", kPaletteNames[t],
                                 std::string(FaceTypeName(static_cast<FaceType>(t))), counts[t]);
  }
  return 0;
}
