#include "polyform/render/renderer.hpp"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include "polyform/render/colours.hpp"
#include "polyform/render/markers.hpp"
#include "polyform/render/mesh.hpp"
#include "polyform/render/overlay.hpp"
#include "polyform/render/text.hpp"

namespace polyform::render {
namespace {

struct MeshRange {
  GLint first = 0;
  GLsizei count = 0;
};

void check_gl(const char* where) {
  const GLenum e = glGetError();
  if (e != GL_NO_ERROR) {
    throw std::runtime_error(std::string("OpenGL error ") + std::to_string(e) + " in " + where);
  }
}

/// A grid spacing of 1, 2 or 5 times a power of ten giving about `lines` lines over `size`.
double grid_step(double size, double lines) {
  const double raw = size / lines;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw) {
      return m * p;
    }
  }
  return 10.0 * p;
}

/// Triangles gathered on the CPU for one draw call: x y z, nx ny nz, r g b a per vertex.
/// Drawing every robot part separately costs llvmpipe a buffer allocation per call, which
/// made 200 robots three times slower than one batched call.
struct Batch {
  std::vector<float> data;

  void add(const Mesh& mesh, const Eigen::Affine3d& transform, Rgba c, double scale = 1.0, double alpha = 1.0) {
    const Eigen::Matrix3d normal_matrix = transform.linear().inverse().transpose();
    const std::array<float, 4> colour{static_cast<float>(std::min(1.0, static_cast<double>(c.r) / 255.0 * scale)),
                                      static_cast<float>(std::min(1.0, static_cast<double>(c.g) / 255.0 * scale)),
                                      static_cast<float>(std::min(1.0, static_cast<double>(c.b) / 255.0 * scale)),
                                      static_cast<float>(alpha)};
    for (std::size_t i = 0; i + 5 < mesh.vertices.size(); i += 6) {
      const Eigen::Vector3d p(mesh.vertices[i], mesh.vertices[i + 1], mesh.vertices[i + 2]);
      const Eigen::Vector3d n(mesh.vertices[i + 3], mesh.vertices[i + 4], mesh.vertices[i + 5]);
      const Eigen::Vector3d tp = transform * p;
      const Eigen::Vector3d tn = (normal_matrix * n).normalized();
      for (int k = 0; k < 3; ++k) {
        data.push_back(static_cast<float>(tp[k]));
      }
      for (int k = 0; k < 3; ++k) {
        data.push_back(static_cast<float>(tn[k]));
      }
      data.insert(data.end(), colour.begin(), colour.end());
    }
  }

  void add_line(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const std::array<float, 4>& ca,
                const std::array<float, 4>& cb) {
    for (int k = 0; k < 3; ++k) {
      data.push_back(static_cast<float>(a[k]));
    }
    data.insert(data.end(), {0.0F, 0.0F, 1.0F});
    data.insert(data.end(), ca.begin(), ca.end());
    for (int k = 0; k < 3; ++k) {
      data.push_back(static_cast<float>(b[k]));
    }
    data.insert(data.end(), {0.0F, 0.0F, 1.0F});
    data.insert(data.end(), cb.begin(), cb.end());
  }
};

constexpr int kBatchStride = 10;               // floats per batched vertex
constexpr double kTrailTolerancePixels = 0.5;  // how far a trail drawn may stray from its points, px

/// A byte offset into the bound vertex buffer, in the pointer form the GL API asks for.
const void* buffer_offset(std::size_t bytes) {
  return reinterpret_cast<const void*>(bytes);  // NOLINT(performance-no-int-to-ptr): GL's convention
}

}  // namespace

struct Renderer::Impl {
  RenderOptions options;
  std::unique_ptr<GlContext> context;
  Font hud_font;
  Font label_font;
  Image image;
  View view;
  GLuint vbo = 0;
  GLuint stream_vbo = 0;
  std::size_t stream_capacity = 0;  // bytes of stream_vbo's storage
  Batch batch;
  Mesh wheel_mesh = unit_cylinder(20);
  Mesh box_mesh = unit_box();
  Mesh shadow_mesh = unit_disc(20);
  std::vector<double> robot_scale;  // per robot of the frame being drawn
  std::vector<bool> robot_detailed;
  GLuint fbo = 0;
  GLuint colour_rb = 0;
  GLuint depth_rb = 0;
  int samples = 0;
  MeshRange box, cylinder, disc, octahedron;

  static std::unique_ptr<GlContext> non_null(std::unique_ptr<GlContext> c) {
    if (!c) {
      throw std::runtime_error("Renderer: no GL context given");
    }
    return c;
  }

  static const RenderOptions& validated(const RenderOptions& o) {
    if (o.width <= 0 || o.height <= 0) {
      throw std::runtime_error("render size must be positive, got " + std::to_string(o.width) + "x" +
                               std::to_string(o.height));
    }
    return o;
  }

  Impl(const RenderOptions& o, std::unique_ptr<GlContext> c)
      : options(validated(o)),
        context(non_null(std::move(c))),
        hud_font(o.font, std::max(12, o.height / 36)),
        label_font(o.font, std::max(10, o.height / 56)),
        image(o.width, o.height) {
    context->make_current(o.width, o.height);
    upload_meshes();
    setup_multisample();
    check_gl("renderer setup");
  }

  ~Impl() {
    try {
      context->make_current(options.width, options.height);
    } catch (const std::exception&) {
      return;  // the objects go with the context
    }
    if (fbo != 0) {
      glDeleteFramebuffers(1, &fbo);
      glDeleteRenderbuffers(1, &colour_rb);
      glDeleteRenderbuffers(1, &depth_rb);
    }
    glDeleteBuffers(1, &vbo);
    glDeleteBuffers(1, &stream_vbo);
  }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  Impl(Impl&&) = delete;
  Impl& operator=(Impl&&) = delete;

  void upload_meshes() {
    std::vector<float> all;
    auto add = [&all](const Mesh& m) {
      MeshRange r{static_cast<GLint>(all.size() / 6U), m.vertex_count()};
      all.insert(all.end(), m.vertices.begin(), m.vertices.end());
      return r;
    };
    box = add(unit_box());
    cylinder = add(unit_cylinder(32));
    disc = add(unit_disc(48));
    octahedron = add(unit_octahedron());
    glGenBuffers(1, &vbo);
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(all.size() * sizeof(float)), all.data(), GL_STATIC_DRAW);
    glGenBuffers(1, &stream_vbo);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }

  /// Draws and empties the batch (mode GL_TRIANGLES or GL_LINES); leaves the static mesh
  /// buffer bound again.
  void flush(GLenum mode) {
    if (batch.data.empty()) {
      return;
    }
    constexpr GLsizei stride = kBatchStride * sizeof(float);
    glBindBuffer(GL_ARRAY_BUFFER, stream_vbo);
    // The buffer's storage is kept and grown, not re-allocated at every draw: for a thousand
    // robots, fresh storage each time cost more in page faults than the drawing.
    const std::size_t bytes = batch.data.size() * sizeof(float);
    if (bytes > stream_capacity) {
      stream_capacity = std::max(bytes, 2 * stream_capacity);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(stream_capacity), nullptr, GL_STREAM_DRAW);
    }
    glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(bytes), batch.data.data());
    glVertexPointer(3, GL_FLOAT, stride, nullptr);
    glNormalPointer(GL_FLOAT, stride, buffer_offset(3 * sizeof(float)));
    glColorPointer(4, GL_FLOAT, stride, buffer_offset(6 * sizeof(float)));
    glEnableClientState(GL_COLOR_ARRAY);
    glDrawArrays(mode, 0, static_cast<GLsizei>(batch.data.size() / kBatchStride));
    glDisableClientState(GL_COLOR_ARRAY);
    batch.data.clear();
    begin_meshes();
  }

  void setup_multisample() {
    if (options.msaa_samples <= 1) {
      return;
    }
    GLint max_samples = 0;
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    samples = std::min(options.msaa_samples, static_cast<int>(max_samples));
    if (samples <= 1) {
      samples = 0;
      return;
    }
    glGenFramebuffers(1, &fbo);
    glGenRenderbuffers(1, &colour_rb);
    glGenRenderbuffers(1, &depth_rb);
    glBindRenderbuffer(GL_RENDERBUFFER, colour_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, options.width, options.height);
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, options.width, options.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colour_rb);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      throw std::runtime_error("OpenGL: the multisample framebuffer is incomplete (try msaa_samples = 0)");
    }
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }

  void draw(const MeshRange& m) const { glDrawArrays(GL_TRIANGLES, m.first, m.count); }

  void begin_meshes() const {
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 6 * sizeof(float), nullptr);
    glNormalPointer(GL_FLOAT, 6 * sizeof(float), buffer_offset(3 * sizeof(float)));
  }

  void end_meshes() const {
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
  }

  void setup_frame(const View& v) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glViewport(0, 0, options.width, options.height);
    glClearColor(0.80F, 0.86F, 0.92F, 1.0F);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixd(v.projection.data());
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixd(v.view.data());

    // One sun-like directional light fixed in the world, plus ambient light.
    const std::array<GLfloat, 4> sun{0.35F, -0.45F, 1.0F, 0.0F};
    const std::array<GLfloat, 4> diffuse{0.75F, 0.75F, 0.72F, 1.0F};
    const std::array<GLfloat, 4> ambient{0.38F, 0.38F, 0.42F, 1.0F};
    const std::array<GLfloat, 4> none{0.0F, 0.0F, 0.0F, 1.0F};
    glLightfv(GL_LIGHT0, GL_POSITION, sun.data());
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse.data());
    glLightfv(GL_LIGHT0, GL_SPECULAR, none.data());
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient.data());
    glLightfv(GL_LIGHT0, GL_AMBIENT, none.data());
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    // Anti-aliased lines (grid, trails, polygon) are cheap, unlike multisampling; they are
    // drawn with blending on.
    if (options.smooth_lines) {
      glEnable(GL_LINE_SMOOTH);
      glHint(GL_LINE_SMOOTH_HINT, GL_NICEST);
    } else {
      glDisable(GL_LINE_SMOOTH);
    }

    if (!v.orthographic) {
      // Fade the far ground into the sky.
      const std::array<GLfloat, 4> fog{0.80F, 0.86F, 0.92F, 1.0F};
      glFogi(GL_FOG_MODE, GL_LINEAR);
      glFogfv(GL_FOG_COLOR, fog.data());
      const double d = (v.eye - Eigen::Vector3d(v.target.x(), v.target.y(), 0.0)).norm();
      glFogf(GL_FOG_START, static_cast<GLfloat>(d * 1.6));
      glFogf(GL_FOG_END, static_cast<GLfloat>(d * 5.0));
      glEnable(GL_FOG);
    } else {
      glDisable(GL_FOG);
    }
  }

  /// The square of ground drawn around the target, m (half side).
  static double ground_half(const View& v) { return v.orthographic ? v.half_size * 4.0 : v.half_size * 6.0; }

  void draw_ground(const View& v) const {
    const double half = ground_half(v);
    const double cx = v.target.x();
    const double cy = v.target.y();
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(1.0F, 1.0F);
    glColor3d(0.90, 0.91, 0.87);
    glNormal3d(0.0, 0.0, 1.0);
    glBegin(GL_QUADS);
    glVertex3d(cx - half, cy - half, 0.0);
    glVertex3d(cx + half, cy - half, 0.0);
    glVertex3d(cx + half, cy + half, 0.0);
    glVertex3d(cx - half, cy + half, 0.0);
    glEnd();
    glDisable(GL_POLYGON_OFFSET_FILL);
    if (!options.grid) {
      return;
    }
    const double step = grid_step(2.0 * v.half_size, 12.0);
    const double major = step * 5.0;
    const double x0 = std::floor((cx - half) / step) * step;
    const double y0 = std::floor((cy - half) / step) * step;
    const int n = static_cast<int>(std::ceil(2.0 * half / step)) + 1;
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    for (const bool majors : {false, true}) {
      glLineWidth(majors ? 1.6F : 1.0F);
      if (majors) {
        glColor3d(0.55, 0.57, 0.55);
      } else {
        glColor3d(0.74, 0.76, 0.73);
      }
      glBegin(GL_LINES);
      for (int i = 0; i <= n; ++i) {
        const double x = x0 + step * static_cast<double>(i);
        const double y = y0 + step * static_cast<double>(i);
        const bool is_major_x = std::fabs(std::remainder(x, major)) < step * 1e-3;
        const bool is_major_y = std::fabs(std::remainder(y, major)) < step * 1e-3;
        if (is_major_x == majors) {
          glVertex3d(x, cy - half, 0.0);
          glVertex3d(x, cy + half, 0.0);
        }
        if (is_major_y == majors) {
          glVertex3d(cx - half, y, 0.0);
          glVertex3d(cx + half, y, 0.0);
        }
      }
      glEnd();
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  void draw_shadows(const SceneFrame& frame) {
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    for (std::size_t i = 0; i < frame.robots.size(); ++i) {
      const RobotView& r = frame.robots[i];
      const double k = robot_scale[i];
      const Eigen::Affine3d t = Eigen::Translation3d(r.x, r.y, 0.005) *
                                Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()) *
                                Eigen::Translation3d(k * r.body.chassis.offset, 0.0, 0.0) *
                                Eigen::Scaling(0.62 * k * std::max(r.body.chassis.length, 2.0 * r.body.wheels.radius),
                                               0.55 * k * (r.body.wheels.track_width + r.body.wheels.width), 1.0);
      if (robot_detailed[i]) batch.add(shadow_mesh, t, Rgba{0, 0, 0, 255}, 1.0, 0.22);
    }
    flush(GL_TRIANGLES);
    glColor4d(0.0, 0.0, 0.0, 0.22);
    for (const Cylinder& o : frame.obstacles) {
      glPushMatrix();
      glTranslated(o.centre.x() + 0.15 * o.radius, o.centre.y() - 0.15 * o.radius, 0.005);
      glScaled(o.radius * 1.08, o.radius * 1.08, 1.0);
      draw(disc);
      glPopMatrix();
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  void draw_trails(const SceneFrame& frame) {
    glEnable(GL_BLEND);
    glDepthMask(GL_FALSE);
    glLineWidth(2.5F);
    for (const Trail& t : frame.trails) {
      if (t.points.size() < 2) {
        continue;
      }
      const Rgba c = robot_colour(t.robot_id);
      const double n = static_cast<double>(t.points.size() - 1);
      auto colour = [&](std::size_t i) {
        return std::array<float, 4>{static_cast<float>(c.r) / 255.0F, static_cast<float>(c.g) / 255.0F,
                                    static_cast<float>(c.b) / 255.0F,
                                    static_cast<float>(0.12 + 0.78 * static_cast<double>(i) / n)};
      };
      // One segment per stretch that is straight to within kTrailTolerancePixels on screen
      // (Reumann-Witkam): a zoomed-out swarm's trails are otherwise hundreds of thousands of
      // sub-pixel segments, which cost llvmpipe more than everything else in the frame.
      const std::vector<Eigen::Vector2d>& p = t.points;
      const Eigen::Vector2d& newest = p.back();
      const double ppm = pixels_per_metre(view, Eigen::Vector3d(newest.x(), newest.y(), 0.0));
      const double step = ppm > 0.0 ? kTrailStepPixels / ppm : 0.0;
      const double tolerance = ppm > 0.0 ? kTrailTolerancePixels / ppm : 0.0;
      std::size_t from = 0;
      while (from + 1 < p.size()) {
        std::size_t end = from + 1;  // the direction: the first point at least `step` on
        while (end + 1 < p.size() && (p[end] - p[from]).squaredNorm() < step * step) ++end;
        const Eigen::Vector2d d = p[end] - p[from];
        const double length = d.norm();
        if (length > 0.0) {
          const Eigen::Vector2d dir = d / length;
          double reach = length;  // how far along dir the segment goes (it never doubles back)
          while (end + 1 < p.size()) {
            const Eigen::Vector2d w = p[end + 1] - p[from];
            const double along = w.dot(dir);
            if (std::abs(w.x() * dir.y() - w.y() * dir.x()) > tolerance || along < reach) break;
            reach = along;
            ++end;
          }
        }
        batch.add_line({p[from].x(), p[from].y(), 0.02}, {p[end].x(), p[end].y(), 0.02}, colour(from), colour(end));
        from = end;
      }
    }
    // Trails are many short segments: smoothed segment ends overlap and, translucent, show as
    // beads; plain wide segments abut cleanly.
    glDisable(GL_LINE_SMOOTH);
    flush(GL_LINES);
    if (options.smooth_lines) {
      glEnable(GL_LINE_SMOOTH);
    }
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
  }

  void draw_polygon(const SceneFrame& frame) const {
    if (frame.polygon.size() < 2) {
      return;
    }
    glEnable(GL_BLEND);
    glLineWidth(3.0F);
    glColor4d(0.10, 0.10, 0.12, 0.80);
    glBegin(GL_LINE_LOOP);
    for (const Eigen::Vector2d& p : frame.polygon) {
      glVertex3d(p.x(), p.y(), 0.04);
    }
    glEnd();
    glDisable(GL_BLEND);
  }

  /// Goal: a red and white target on the ground with a pole and a flag.
  void draw_goal(const SceneFrame& frame, double marker) const {
    if (!frame.goal) {
      return;
    }
    const Eigen::Vector2d g = *frame.goal;
    const std::array<double, 3> radii{1.0, 0.66, 0.33};
    for (std::size_t i = 0; i < radii.size(); ++i) {
      if (i % 2 == 0) {
        glColor3d(0.85, 0.12, 0.12);
      } else {
        glColor3d(0.97, 0.97, 0.97);
      }
      glPushMatrix();
      glTranslated(g.x(), g.y(), 0.01 + 0.004 * static_cast<double>(i));
      glScaled(radii[i] * marker, radii[i] * marker, 1.0);
      draw(disc);
      glPopMatrix();
    }
    glEnable(GL_LIGHTING);
    glColor3d(0.25, 0.25, 0.25);
    glPushMatrix();
    glTranslated(g.x(), g.y(), 1.0 * marker);
    glScaled(0.05 * marker, 0.05 * marker, 2.0 * marker);
    draw(cylinder);
    glPopMatrix();
    glColor3d(0.90, 0.15, 0.15);
    glPushMatrix();
    glTranslated(g.x() + 0.35 * marker, g.y(), 1.75 * marker);
    glScaled(0.7 * marker, 0.04 * marker, 0.45 * marker);
    draw(box);
    glPopMatrix();
    glDisable(GL_LIGHTING);
  }

  /// The centre point: a floating yellow diamond over a small ground dot.
  void draw_centre(const SceneFrame& frame, double marker) const {
    if (!frame.centre) {
      return;
    }
    const Eigen::Vector2d c = *frame.centre;
    glColor3d(0.15, 0.15, 0.15);
    glPushMatrix();
    glTranslated(c.x(), c.y(), 0.03);
    glScaled(0.25 * marker, 0.25 * marker, 1.0);
    draw(disc);
    glPopMatrix();
    glEnable(GL_LIGHTING);
    glColor3d(1.0, 0.82, 0.10);
    glPushMatrix();
    glTranslated(c.x(), c.y(), 0.9 * marker);
    glScaled(0.32 * marker, 0.32 * marker, 0.5 * marker);
    draw(octahedron);
    glPopMatrix();
    glDisable(GL_LIGHTING);
  }

  void draw_obstacles(const SceneFrame& frame) const {
    glEnable(GL_LIGHTING);
    for (const Cylinder& o : frame.obstacles) {
      glColor3d(0.58, 0.50, 0.42);
      glPushMatrix();
      glTranslated(o.centre.x(), o.centre.y(), 0.5 * o.height);
      glScaled(o.radius, o.radius, o.height);
      draw(cylinder);
      glPopMatrix();
    }
    glDisable(GL_LIGHTING);
  }

  void draw_robots(const SceneFrame& frame) {
    glEnable(GL_LIGHTING);
    for (std::size_t i = 0; i < frame.robots.size(); ++i) {
      const RobotView& r = frame.robots[i];
      const RobotBody& b = r.body;
      const Rgba c = r.active ? robot_colour(r.id) : failed_colour();
      // Scaled about the axle midpoint on the ground when too small to see (robot_draw_scale).
      const Eigen::Affine3d pose = Eigen::Translation3d(r.x, r.y, 0.0) *
                                   Eigen::AngleAxisd(r.theta, Eigen::Vector3d::UnitZ()) *
                                   Eigen::Scaling(robot_scale[i]);
      // Chassis, slightly below the top of the wheels.
      const double zc =
          std::max(b.wheels.radius + 0.5 * b.chassis.height - 0.35 * b.wheels.radius, 0.5 * b.chassis.height);
      batch.add(box_mesh,
                pose * Eigen::Translation3d(b.chassis.offset, 0.0, zc) *
                    Eigen::Scaling(b.chassis.length, b.chassis.width, b.chassis.height),
                c);
      // A white plate on top at the front shows the heading.
      batch.add(
          box_mesh,
          pose * Eigen::Translation3d(b.chassis.offset + 0.32 * b.chassis.length, 0.0, zc + 0.52 * b.chassis.height) *
              Eigen::Scaling(0.28 * b.chassis.length, 0.6 * b.chassis.width, 0.06 * b.chassis.height),
          Rgba{245, 245, 245, 255});
      // Wheels: axis along the body's y, in a dark shade of the robot's colour; left out when
      // the robot is a few pixels long.
      for (const double side : {-1.0, 1.0}) {
        if (!robot_detailed[i]) break;
        batch.add(wheel_mesh,
                  pose * Eigen::Translation3d(0.0, side * 0.5 * b.wheels.track_width, b.wheels.radius) *
                      Eigen::AngleAxisd(std::numbers::pi / 2.0, Eigen::Vector3d::UnitX()) *
                      Eigen::Scaling(b.wheels.radius, b.wheels.radius, b.wheels.width),
                  c, 0.42);
      }
    }
    flush(GL_TRIANGLES);
    glDisable(GL_LIGHTING);
  }

  /// Each robot's draw scale and level of detail for this view (markers.hpp).
  void size_robots(const SceneFrame& frame, const View& v) {
    robot_scale.resize(frame.robots.size());
    robot_detailed.resize(frame.robots.size());
    for (std::size_t i = 0; i < frame.robots.size(); ++i) {
      const RobotView& r = frame.robots[i];
      const double ppm = pixels_per_metre(v, Eigen::Vector3d(r.x, r.y, 0.0));
      robot_scale[i] = robot_draw_scale(r.body, ppm);
      robot_detailed[i] = robot_extent(r.body) * robot_scale[i] * ppm >= kDetailedRobotPixels;
    }
  }

  const Image& render(const SceneFrame& frame, const View& v) {
    context->make_current(options.width, options.height);
    view = v;
    setup_frame(v);
    begin_meshes();
    // Markers stay visible when zoomed out: at least about 1.5% of the framed region.
    const double marker = std::max(1.0, 0.03 * v.half_size);
    size_robots(frame, v);
    draw_ground(v);
    draw_shadows(frame);
    draw_trails(frame);
    draw_polygon(frame);
    draw_goal(frame, marker);
    draw_obstacles(frame);
    draw_robots(frame);
    draw_centre(frame, marker);
    end_meshes();
    if (fbo != 0) {
      glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo);
      glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
      glBlitFramebuffer(0, 0, options.width, options.height, 0, 0, options.width, options.height, GL_COLOR_BUFFER_BIT,
                        GL_NEAREST);
      glBindFramebuffer(GL_FRAMEBUFFER, 0);
    }
    glFinish();
    check_gl("render");
    std::memcpy(image.rgba.data(), context->pixels(), image.rgba.size());
    if (options.robot_labels) {
      std::vector<PixelRect> reserved;
      if (options.hud) reserved.push_back(hud_box(frame, hud_font));
      draw_robot_labels(image, frame, v, label_font, reserved);
    }
    if (options.hud) {
      draw_hud(image, frame, hud_font);
    }
    return image;
  }
};

Renderer::Renderer(const RenderOptions& options) : Renderer(options, make_offscreen_context()) {}

Renderer::Renderer(const RenderOptions& options, std::unique_ptr<GlContext> context)
    : impl_(std::make_unique<Impl>(options, std::move(context))) {}

Renderer::~Renderer() = default;

const Image& Renderer::render(const SceneFrame& frame) {
  return impl_->render(frame, make_view(frame, impl_->options.camera, impl_->options.width, impl_->options.height));
}

const Image& Renderer::render(const SceneFrame& frame, const View& view) { return impl_->render(frame, view); }

const RenderOptions& Renderer::options() const { return impl_->options; }
const View& Renderer::last_view() const { return impl_->view; }
void Renderer::set_camera(const CameraOptions& camera) { impl_->options.camera = camera; }

}  // namespace polyform::render
