#include "render/overlay.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>

#include "render/colormap.hpp"
#include "render/gl_program.hpp"
#include "render/shaders.hpp"

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

namespace tinydem::render {

namespace {

const float kInk[4] = {0.08f, 0.08f, 0.10f, 1.0f};
const float kPanel[4] = {1.0f, 1.0f, 1.0f, 0.72f};
constexpr float kLine = 12;  // stb_easy_font's line height, in font pixels; glyphs are about 7 tall

struct Painter {
  std::vector<OverlayVertex>& out;
  float unit;

  void quad(float x0, float y0, float x1, float y1, const float* c0, const float* c1 = nullptr) {
    if (!c1) c1 = c0;  // c0 along the top edge, c1 along the bottom edge
    const OverlayVertex a{{x0, y0}, {c0[0], c0[1], c0[2], c0[3]}}, b{{x1, y0}, {c0[0], c0[1], c0[2], c0[3]}};
    const OverlayVertex c{{x1, y1}, {c1[0], c1[1], c1[2], c1[3]}}, d{{x0, y1}, {c1[0], c1[1], c1[2], c1[3]}};
    out.insert(out.end(), {a, b, c, a, c, d});
  }

  // Text with its top left at (x, y); only printable ASCII (others become '?').
  void text(float x, float y, std::string s) {
    for (char& ch : s)
      if (ch < 32 || ch > 126) ch = '?';
    std::vector<char> buffer(s.size() * 600 + 64);  // stb_easy_font: at most ~500 bytes per character
    const int quads = stb_easy_font_print(0, 0, s.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
    const float* v = reinterpret_cast<const float*>(buffer.data());  // 4 vertices of 16 bytes per quad
    for (int q = 0; q < quads; ++q, v += 16)
      quad(x + unit * v[0], y + unit * v[1], x + unit * v[8], y + unit * v[9], kInk);
  }

  float width(std::string s) const {
    for (char& ch : s)
      if (ch < 32 || ch > 126) ch = '?';
    return unit * static_cast<float>(stb_easy_font_width(s.data()));
  }
};

std::string format(const char* f, double x) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, f, x);
  return buffer;
}

// The widest text of the same shape as s: each digit the widest digit.
std::string widest_digits(std::string s) {
  char widest = '0';
  for (char c = '0'; c <= '9'; ++c) {
    char a[2] = {c, 0}, b[2] = {widest, 0};
    if (stb_easy_font_width(a) > stb_easy_font_width(b)) widest = c;
  }
  for (char& c : s)
    if (c >= '0' && c <= '9') c = widest;
  return s;
}

// One line of the panel: pieces of text, each left-aligned at its x or,
// for numbers, right-aligned in a field that fits the widest the run shows.
struct Piece {
  std::string text;
  float x, width;  // its field; right-aligned when width > 0
};

void info_panel(Painter& p, const RenderSettings& s, const FrameInput& f) {
  const OverlayLayout& l = s.layout;
  const float u = p.unit, margin = 6 * u, pad = 3 * u;
  // A number right-aligned in a field as wide as the widest of now and most.
  auto field = [&](std::vector<Piece>& line, float& x, const std::string& now, const std::string& most) {
    const float w = std::max(p.width(now), p.width(widest_digits(most)));
    line.push_back({now, x, w});
    x += w;
  };
  auto label = [&](std::vector<Piece>& line, float& x, const std::string& text) {
    line.push_back({text, x, 0});
    x += p.width(text);
  };

  std::vector<std::vector<Piece>> lines;
  std::vector<float> widths;
  if (!s.title.empty()) {
    lines.push_back({{s.title, 0, 0}});
    widths.push_back(p.width(s.title));
  }
  {
    std::vector<Piece> line;
    float x = 0;
    if (f.has_time) {
      label(line, x, "t = ");
      field(line, x, time_text(f.time, l.frame_interval), time_text(std::max(l.max_time, f.time), l.frame_interval));
      label(line, x, " s   ");
    }
    label(line, x, "frame ");
    field(line, x, std::to_string(f.frame), std::to_string(std::max(l.max_frame, f.frame)));
    lines.push_back(line);
    widths.push_back(x);
  }
  {
    std::vector<Piece> line;
    float x = 0;
    const long long n = static_cast<long long>(f.count());
    field(line, x, std::to_string(n), std::to_string(std::max(l.max_count, n)));
    label(line, x, std::max(l.max_count, n) == 1 ? " particle" : " particles");
    lines.push_back(line);
    widths.push_back(x);
  }

  const float w = *std::max_element(widths.begin(), widths.end());
  const float h = (kLine * (lines.size() - 1) + 7) * u;
  p.quad(margin, margin, margin + w + 2 * pad, margin + h + 2 * pad, kPanel);
  for (std::size_t k = 0; k < lines.size(); ++k)
    for (const Piece& q : lines[k]) {
      const float x = q.width > 0 ? q.x + q.width - p.width(q.text) : q.x;
      p.text(margin + pad + x, margin + pad + kLine * u * k, q.text);
    }
}

// In the bottom right corner: the name and unit, the bar (viridis from hi at
// the top to lo at the bottom) and the two ends of the range.
void color_bar(Painter& p, const RenderSettings& s, int width, int height) {
  const std::string name = color_bar_label(s);
  const std::string hi = format("%.3g", s.range_hi), lo = format("%.3g", s.range_lo);
  const float u = p.unit, margin = 6 * u, pad = 3 * u, bar_w = 6 * u;
  const float bar_h = std::max(0.3f * height, 3 * kLine * u);
  const float label_w = std::max(p.width(hi), p.width(lo));
  const float panel_w = std::max(p.width(name), bar_w + 2 * u + label_w) + 2 * pad;
  const float panel_h = kLine * u + bar_h + 2 * pad;
  const float x0 = width - margin - panel_w, y0 = height - margin - panel_h;
  const float bar_x = x0 + pad, bar_y = y0 + pad + kLine * u;
  p.quad(x0, y0, x0 + panel_w, y0 + panel_h, kPanel);
  p.text(x0 + pad, y0 + pad, name);
  constexpr int kSteps = 32;
  for (int k = 0; k < kSteps; ++k) {
    const glm::vec3 top = viridis(1.0 - double(k) / kSteps), bottom = viridis(1.0 - double(k + 1) / kSteps);
    const float ct[4] = {top.r, top.g, top.b, 1}, cb[4] = {bottom.r, bottom.g, bottom.b, 1};
    p.quad(bar_x, bar_y + bar_h * k / kSteps, bar_x + bar_w, bar_y + bar_h * (k + 1) / kSteps, ct, cb);
  }
  p.text(bar_x + bar_w + 2 * u, bar_y, hi);
  p.text(bar_x + bar_w + 2 * u, bar_y + bar_h - 7 * u, lo);
}

// In the bottom right corner, when colouring by material: a square of each
// material's colour and its name, one line each, in material order; those
// that do not fit the picture's height end in a line "+N more".
void material_legend(Painter& p, const RenderSettings& s, const FrameInput& f, int width, int height) {
  const std::vector<LegendEntry> entries = material_legend_entries(s, f);
  const float u = p.unit, margin = 6 * u, pad = 3 * u, square = 7 * u, gap = 3 * u, line = kLine * u;
  // The top left panel takes about four lines; the legend keeps clear of it.
  const int fit = std::max(1, static_cast<int>((height - 2 * margin - 2 * pad - 4 * line - 7 * u) / line) + 1);
  const std::size_t shown = entries.size() <= std::size_t(fit) ? entries.size() : std::size_t(std::max(fit - 1, 0));
  const std::string more = "+" + std::to_string(entries.size() - shown) + " more";
  float text_w = shown < entries.size() ? p.width(more) : 0;
  for (std::size_t k = 0; k < shown; ++k) text_w = std::max(text_w, p.width(entries[k].name));
  const std::size_t lines = shown + (shown < entries.size() ? 1 : 0);
  const float panel_w = square + gap + text_w + 2 * pad;
  const float panel_h = line * static_cast<float>(lines - 1) + 7 * u + 2 * pad;
  const float x0 = width - margin - panel_w, y0 = height - margin - panel_h;
  p.quad(x0, y0, x0 + panel_w, y0 + panel_h, kPanel);
  for (std::size_t k = 0; k < shown; ++k) {
    const float y = y0 + pad + line * static_cast<float>(k);
    const glm::vec3 c = material_color(entries[k].material);
    const float rgba[4] = {c.r, c.g, c.b, 1};
    p.quad(x0 + pad, y, x0 + pad + square, y + square, rgba);
    p.text(x0 + pad + square + gap, y, entries[k].name);
  }
  if (shown < entries.size()) p.text(x0 + pad + square + gap, y0 + pad + line * static_cast<float>(shown), more);
}

}  // namespace

std::vector<LegendEntry> material_legend_entries(const RenderSettings& s, const FrameInput& f) {
  constexpr std::size_t kNameChars = 24;  // longer names are cut, ending in "..."
  std::vector<bool> listed(s.material_names.size(), true);
  if (f.material.empty()) {
    if (listed.empty()) listed.push_back(true);  // every particle of material 0
  } else {
    for (std::size_t i = 0; i < f.material.size; ++i) {
      if (f.material[i] >= listed.size()) listed.resize(f.material[i] + 1u, false);
      listed[f.material[i]] = true;
    }
  }
  std::vector<LegendEntry> out;
  for (std::size_t m = 0; m < listed.size(); ++m) {
    if (!listed[m]) continue;
    std::string name = m < s.material_names.size() && !s.material_names[m].empty() ? s.material_names[m]
                                                                                   : "material " + std::to_string(m);
    if (name.size() > kNameChars) name = name.substr(0, kNameChars - 3) + "...";
    out.push_back({static_cast<std::uint32_t>(m), name});
  }
  return out;
}

int time_decimals(double frame_interval) {
  if (!(frame_interval > 0) || !std::isfinite(frame_interval)) return -1;
  int d = 0;
  while (d < 9 && std::pow(10.0, -d) > frame_interval * (1 + 1e-9)) ++d;
  // An interval such as 0.25 s or 0.125 s shows exactly, with up to two more.
  for (int e = d; e <= std::min(d + 2, 9); ++e) {
    const double scaled = frame_interval * std::pow(10.0, e);
    if (std::abs(scaled - std::round(scaled)) <= 1e-6 * scaled) return e;
  }
  return d;
}

std::string time_text(double time, double frame_interval) {
  const int d = time_decimals(frame_interval);
  if (d < 0) return format("%.4g", time);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", d, time);
  std::string t = buffer;
  if (t.find_first_not_of("-0.") == std::string::npos && t[0] == '-') t.erase(0, 1);  // no "-0.00"
  return t;
}

std::string color_bar_label(const RenderSettings& s) {
  switch (s.color_by) {
    case ColorBy::Radius: return "radius m";
    case ColorBy::Speed: return "speed m/s";
    case ColorBy::Force: return "force N";
    case ColorBy::Value: return s.value_name.empty() ? "value" : s.value_name;
    default: return "";
  }
}

std::vector<OverlayVertex> overlay_geometry(const RenderSettings& s, const FrameInput& f, int width, int height,
                                            float unit) {
  std::vector<OverlayVertex> out;
  if (!s.overlay) return out;
  Painter p{out, unit};
  info_panel(p, s, f);
  if (!color_bar_label(s).empty()) color_bar(p, s, width, height);
  if (s.color_by == ColorBy::Material) material_legend(p, s, f, width, height);
  return out;
}

OverlayPass::OverlayPass() {
  program_ = link_program("overlay", shaders::overlay_vertex(), shaders::overlay_fragment());
  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &buffer_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  const GLsizei stride = sizeof(OverlayVertex);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(offsetof(OverlayVertex, pos)));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, stride,
                        reinterpret_cast<const void*>(offsetof(OverlayVertex, color)));
  glBindVertexArray(0);
  check_gl("overlay setup");
}

OverlayPass::~OverlayPass() {
  glDeleteBuffers(1, &buffer_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void OverlayPass::draw(const std::vector<OverlayVertex>& triangles, int width, int height) const {
  if (triangles.empty()) return;
  glUseProgram(program_);
  set_uniform(program_, "u_size", glm::vec2(width, height));
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(triangles.size() * sizeof(OverlayVertex)), triangles.data(),
               GL_STREAM_DRAW);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(triangles.size()));
  glDisable(GL_BLEND);
}

}  // namespace tinydem::render
