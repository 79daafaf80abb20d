#include "polyform/render/canvas.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>

namespace polyform::render {
namespace {

void colour(Rgba c) { glColor4ub(c.r, c.g, c.b, c.a); }

/// A thick segment as a quad (GL wide lines are not anti-aliased in every implementation).
void segment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, double width) {
  const Eigen::Vector2d d = b - a;
  const double len = d.norm();
  if (len < 1e-9) {
    return;
  }
  const Eigen::Vector2d n = Eigen::Vector2d(-d.y(), d.x()) / len * (width / 2.0);
  glVertex2d(a.x() + n.x(), a.y() + n.y());
  glVertex2d(a.x() - n.x(), a.y() - n.y());
  glVertex2d(b.x() - n.x(), b.y() - n.y());
  glVertex2d(b.x() + n.x(), b.y() + n.y());
}

void round_join(const Eigen::Vector2d& p, double radius) {
  constexpr int kSegments = 12;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(p.x(), p.y());
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / kSegments;
    glVertex2d(p.x() + radius * std::cos(a), p.y() + radius * std::sin(a));
  }
  glEnd();
}

}  // namespace

Canvas::Canvas(int width, int height, const std::filesystem::path& font)
    : width_(width), height_(height), font_path_(font), context_(make_offscreen_context()) {
  context_->make_current(width, height);
  (void)this->font(12);  // fail early if the font is missing
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  const int samples = std::min(8, static_cast<int>(max_samples));
  if (samples > 1) {
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &colour_rb_);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb_);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb_);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &colour_rb_);
      fbo_ = 0;
      colour_rb_ = 0;
    }
  }
  glViewport(0, 0, width, height);
  glClearColor(1.0F, 1.0F, 1.0F, 1.0F);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glOrtho(0.0, static_cast<double>(width), static_cast<double>(height), 0.0, -1.0, 1.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
}

Canvas::~Canvas() {
  if (fbo_ == 0) {
    return;
  }
  try {
    context_->make_current(width_, height_);
  } catch (const std::exception&) {
    return;  // the objects go with the context
  }
  glDeleteFramebuffers(1, &fbo_);
  glDeleteRenderbuffers(1, &colour_rb_);
}

Font& Canvas::font(int size) {
  auto it = fonts_.find(size);
  if (it == fonts_.end()) {
    it = fonts_.emplace(size, Font(font_path_, size)).first;
  }
  return it->second;
}

void Canvas::polyline(const std::vector<Eigen::Vector2d>& points, Rgba c, double width, bool closed, bool dashed) {
  context_->make_current(width_, height_);
  if (points.size() < 2) {
    return;
  }
  colour(c);
  const std::size_t n = closed ? points.size() : points.size() - 1;
  glBegin(GL_QUADS);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = points[i];
    const Eigen::Vector2d& b = points[(i + 1) % points.size()];
    if (!dashed) {
      segment(a, b, width);
      continue;
    }
    const double len = (b - a).norm();
    constexpr double kOn = 8.0;
    constexpr double kOff = 6.0;
    for (double s = 0.0; s < len; s += kOn + kOff) {
      segment(a + (b - a) * (s / len), a + (b - a) * (std::min(s + kOn, len) / len), width);
    }
  }
  glEnd();
  if (!dashed && width > 1.5) {
    // Round joins so that thick paths have no notches (drawn opaque-on-opaque: same colour).
    for (std::size_t i = closed ? 0 : 1; i < (closed ? points.size() : points.size() - 1); ++i) {
      round_join(points[i], width / 2.0);
    }
  }
}

void Canvas::disc(const Eigen::Vector2d& centre, double radius, Rgba fill) {
  context_->make_current(width_, height_);
  colour(fill);
  constexpr int kSegments = 64;
  glBegin(GL_TRIANGLE_FAN);
  glVertex2d(centre.x(), centre.y());
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / kSegments;
    glVertex2d(centre.x() + radius * std::cos(a), centre.y() + radius * std::sin(a));
  }
  glEnd();
}

void Canvas::ring(const Eigen::Vector2d& centre, double radius, Rgba c, double width) {
  context_->make_current(width_, height_);
  colour(c);
  constexpr int kSegments = 96;
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= kSegments; ++i) {
    const double a = 2.0 * std::numbers::pi * static_cast<double>(i) / kSegments;
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    const Eigen::Vector2d outer = centre + (radius + width / 2.0) * dir;
    const Eigen::Vector2d inner = centre + std::max(0.0, radius - width / 2.0) * dir;
    glVertex2d(outer.x(), outer.y());
    glVertex2d(inner.x(), inner.y());
  }
  glEnd();
}

void Canvas::rect(double x, double y, double w, double h, Rgba fill) {
  context_->make_current(width_, height_);
  colour(fill);
  glBegin(GL_QUADS);
  glVertex2d(x, y);
  glVertex2d(x + w, y);
  glVertex2d(x + w, y + h);
  glVertex2d(x, y + h);
  glEnd();
}

void Canvas::text(double x, double y, const std::string& utf8, int size, Rgba c, Align h, Align v, Rotation rotation) {
  texts_.push_back({x, y, utf8, size, c, h, v, rotation});
}

Image Canvas::finish() {
  context_->make_current(width_, height_);
  if (fbo_ != 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  glFinish();
  if (glGetError() != GL_NO_ERROR) {
    throw std::runtime_error("OpenGL error while drawing a figure");
  }
  Image image(width_, height_);
  std::memcpy(image.rgba.data(), context_->pixels(), image.rgba.size());
  for (const TextItem& t : texts_) {
    Font& f = font(t.size);
    const TextMask mask = f.render(t.text);
    // The box as placed on the image, and where the baseline falls in it.
    const bool turned = t.rotation == Rotation::Ccw90;
    const int bw = turned ? mask.height : mask.width;
    const int bh = turned ? mask.width : mask.height;
    double x = t.x;
    double y = t.y;
    if (!turned) {
      x -= t.h == Align::Centre ? bw / 2.0 : (t.h == Align::End ? bw : 0.0);
      y -= t.v == Align::Centre ? (mask.baseline - f.ascender() / 2.0) : (t.v == Align::End ? mask.baseline : 0.0);
    } else {
      // Turned: "horizontal" alignment runs along the image's y axis (start = bottom).
      y -= t.h == Align::Centre ? bh / 2.0 : (t.h == Align::End ? 0.0 : bh);
      x -= t.v == Align::Centre ? bw / 2.0 : (t.v == Align::End ? mask.baseline : 0.0);
    }
    blit(image, mask, static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), t.colour, t.rotation);
  }
  return image;
}

}  // namespace polyform::render
