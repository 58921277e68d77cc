#include "ptm/tortuosity_files.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "util/atomic_file.h"
#include "util/error.h"
#include "util/number_text.h"

namespace pb::ptm {
namespace {

void put(std::FILE* file, const std::string& text) { std::fwrite(text.data(), 1, text.size(), file); }

std::string number(double v) {
  if (std::isnan(v)) return "nan";
  std::string text;
  append_number(text, v);
  return text;
}

// Short labels for the SVG (the CSV keeps 17 digits).
std::string label(double v, int digits) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -digits)) v = 0;  // no "-0.0000" for round-off
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, v);
  return buffer;
}

// Viridis, sampled at 9 points (matplotlib's table), interpolated linearly: perceptually
// uniform and readable in grey print, unlike the rainbow scales of older papers.
std::string viridis(double t) {
  static const std::array<std::array<double, 3>, 9> anchors = {{{0.267, 0.005, 0.329},
                                                                 {0.283, 0.141, 0.458},
                                                                 {0.254, 0.265, 0.530},
                                                                 {0.207, 0.372, 0.553},
                                                                 {0.164, 0.471, 0.558},
                                                                 {0.128, 0.567, 0.551},
                                                                 {0.135, 0.659, 0.518},
                                                                 {0.478, 0.821, 0.318},
                                                                 {0.993, 0.906, 0.144}}};
  t = std::clamp(t, 0.0, 1.0) * 8.0;
  const std::size_t k = std::min<std::size_t>(7, static_cast<std::size_t>(t));
  const double f = t - static_cast<double>(k);
  char buffer[8];
  int rgb[3];
  for (std::size_t c = 0; c < 3; ++c)
    rgb[c] = static_cast<int>(std::lround(255.0 * ((1 - f) * anchors[k][c] + f * anchors[k + 1][c])));
  std::snprintf(buffer, sizeof buffer, "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
  return buffer;
}

const char* axis_names(int axis) {
  static const char* names[3] = {"yzx", "zxy", "xyz"};  // lateral u, v and the path axis
  return names[axis];
}

}  // namespace

void write_tau_map_csv(const GridResult& r, const std::string& path) {
  write_file_atomically(path, [&](std::FILE* file) {
    put(file, "# porebed tortuosity map: " + std::to_string(r.nx) + " x " + std::to_string(r.ny) +
                  " start points, paths along " + axis_names(r.axis)[2] + ", tau_mean " + number(r.summary.tau_mean) +
                  "\ni,j,x,y,z,tau,status,path_id\n");
    std::string line;
    for (std::size_t s = 0; s < r.starts(); ++s) {
      const Point p = r.start_point(s);
      line = std::to_string(s % static_cast<std::size_t>(r.nx)) + "," + std::to_string(s / static_cast<std::size_t>(r.nx));
      for (double c : p) line += "," + number(c);
      line += "," + number(r.tau(s)) + "," + std::to_string(static_cast<int>(r.status(s))) + "," +
              std::to_string(r.path_of_start[s]) + "\n";
      put(file, line);
    }
  });
}

void write_tau_heatmap_svg(const GridResult& r, const std::string& path) {
  // Cells keep the aspect ratio of the grid area; the longer side is 600 px.
  const double extent_u = r.du * r.nx, extent_v = r.dv * r.ny;
  const double scale = 600.0 / std::max(extent_u, extent_v);
  const double width = extent_u * scale, height = extent_v * scale;
  const double cell_w = width / r.nx, cell_h = height / r.ny;
  const double left = 60, top = 40, bar_left = left + width + 30;
  const double lo = r.summary.tau_min, hi = r.summary.tau_max;
  const bool have_range = std::isfinite(lo) && std::isfinite(hi);
  const double span = have_range && hi > lo ? hi - lo : 1.0;
  const char* names = axis_names(r.axis);
  write_file_atomically(path, [&](std::FILE* file) {
    put(file, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  label(bar_left + 110, 0) + "\" height=\"" + label(top + height + 60, 0) +
                  "\" font-family=\"sans-serif\" font-size=\"13\">\n");
    put(file, "<title>geometric tortuosity map</title>\n<text x=\"" + label(left, 0) + "\" y=\"24\">geometric tortuosity, " +
                  std::to_string(r.nx) + " x " + std::to_string(r.ny) + " paths along " + names[2] + ": mean " +
                  (have_range ? label(r.summary.tau_mean, 4) : std::string("-")) + ", " +
                  std::to_string(r.summary.paths_failed) + " failed</text>\n");
    put(file, "<g shape-rendering=\"crispEdges\">\n");
    // One rectangle per run of equal colour along a row: paths are shared by whole patches of
    // start points (Fig. 16), so this keeps even a 1000 x 1000 map small.
    const std::size_t nx = static_cast<std::size_t>(r.nx);
    const auto colour_of = [&](std::size_t s) {
      const double tau = r.tau(s);
      return std::isnan(tau) ? std::string("#9e9e9e") : viridis((tau - lo) / span);
    };
    for (std::size_t j = 0; j < static_cast<std::size_t>(r.ny); ++j)
      for (std::size_t i = 0; i < nx;) {
        const std::string colour = colour_of(i + nx * j);
        std::size_t end = i + 1;
        while (end < nx && colour_of(end + nx * j) == colour) ++end;
        // Slight overdraw (+0.5 px) hides the hairline gaps renderers leave between cells.
        put(file, "<rect x=\"" + label(left + static_cast<double>(i) * cell_w, 2) + "\" y=\"" +
                      label(top + height - static_cast<double>(j + 1) * cell_h, 2) + "\" width=\"" +
                      label(static_cast<double>(end - i) * cell_w + 0.5, 2) + "\" height=\"" +
                      label(cell_h + 0.5, 2) + "\" fill=\"" + colour + "\"/>\n");
        i = end;
      }
    put(file, "</g>\n");
    put(file, "<rect x=\"" + label(left, 2) + "\" y=\"" + label(top, 2) + "\" width=\"" + label(width, 2) +
                  "\" height=\"" + label(height, 2) + "\" fill=\"none\" stroke=\"black\"/>\n");
    put(file, "<text x=\"" + label(left + width / 2, 1) + "\" y=\"" + label(top + height + 22, 1) +
                  "\" text-anchor=\"middle\">" + names[0] + " [m]: " + label(r.u0, 4) + " .. " +
                  label(r.u0 + extent_u, 4) + "</text>\n");
    put(file, "<text transform=\"translate(" + label(left - 12, 1) + "," + label(top + height / 2, 1) +
                  ") rotate(-90)\" text-anchor=\"middle\">" + names[1] + " [m]: " + label(r.v0, 4) + " .. " +
                  label(r.v0 + extent_v, 4) + "</text>\n");
    // Colour bar: 64 bands from tau_min (bottom) to tau_max (top).
    for (int k = 0; k < 64; ++k)
      put(file, "<rect x=\"" + label(bar_left, 1) + "\" y=\"" + label(top + height * (63 - k) / 64.0, 2) +
                    "\" width=\"20\" height=\"" + label(height / 64.0 + 0.5, 2) + "\" fill=\"" + viridis(k / 63.0) +
                    "\"/>\n");
    put(file, "<text x=\"" + label(bar_left + 26, 1) + "\" y=\"" + label(top + 10, 1) + "\">" +
                  (have_range ? label(hi, 4) : std::string("-")) + "</text>\n<text x=\"" + label(bar_left + 26, 1) +
                  "\" y=\"" + label(top + height, 1) + "\">" + (have_range ? label(lo, 4) : std::string("-")) +
                  "</text>\n<text x=\"" + label(bar_left, 1) + "\" y=\"" + label(top + height + 22, 1) +
                  "\">tau</text>\n</svg>\n");
  });
}

void write_paths_vtk(const GridResult& r, const std::string& path) {
  if (!r.has_polylines)
    throw Error(ErrorKind::Unsupported,
                "the grid was run without polylines; set the option polylines = 1 to write paths");
  std::vector<std::int64_t> starts(r.paths.size(), 0);
  for (std::int32_t p : r.path_of_start)
    if (p >= 0) ++starts[static_cast<std::size_t>(p)];
  std::vector<std::size_t> ok;
  std::size_t points = 0;
  for (std::size_t p = 0; p < r.paths.size(); ++p)
    if (r.paths[p].status == PathStatus::Ok) {
      ok.push_back(p);
      points += r.paths[p].polyline.size();
    }
  write_file_atomically(path, [&](std::FILE* file) {
    put(file, "# vtk DataFile Version 3.0\nporebed PTM paths [m]: " + std::to_string(ok.size()) +
                  " distinct paths of " + std::to_string(r.starts()) + " start points\nASCII\nDATASET POLYDATA\nPOINTS " +
                  std::to_string(points) + " double\n");
    for (std::size_t p : ok)
      for (const Point& q : r.paths[p].polyline) put(file, number(q[0]) + " " + number(q[1]) + " " + number(q[2]) + "\n");
    put(file, "LINES " + std::to_string(ok.size()) + " " + std::to_string(ok.size() + points) + "\n");
    std::size_t next = 0;
    for (std::size_t p : ok) {
      std::string line = std::to_string(r.paths[p].polyline.size());
      for (std::size_t k = 0; k < r.paths[p].polyline.size(); ++k) line += " " + std::to_string(next++);
      put(file, line + "\n");
    }
    put(file, "CELL_DATA " + std::to_string(ok.size()) + "\nSCALARS tau double 1\nLOOKUP_TABLE default\n");
    for (std::size_t p : ok) put(file, number(r.paths[p].tau) + "\n");
    put(file, "SCALARS starts int 1\nLOOKUP_TABLE default\n");
    for (std::size_t p : ok) put(file, std::to_string(starts[p]) + "\n");
  });
}

}  // namespace pb::ptm
