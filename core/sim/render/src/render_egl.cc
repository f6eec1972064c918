// The "egl" depth renderer: OpenGL 4.5 core through EGL with no window system. Display:
// a hardware EGL device (EGL_EXT_platform_device), else Mesa's surfaceless platform
// (llvmpipe on a machine without a GPU), else any EGL device. The context is made
// current with no surface; depth goes to an FBO with a GL_DEPTH_COMPONENT32F
// renderbuffer (reversed-Z, infinite far plane: depth = near / z, so float precision
// is relative and uniform), a GL_R8UI colour attachment holds each pixel's no-return level.
#define EGL_EGLEXT_PROTOTYPES 0
#define GL_GLEXT_PROTOTYPES 1
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/glcorearb.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "ggtwin/error.h"
#include "render_backends.h"

namespace ggtwin::sim::detail {
namespace {

const char* egl_error_name(EGLint e) {
  switch (e) {
    case EGL_SUCCESS:
      return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED:
      return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS:
      return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC:
      return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE:
      return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG:
      return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT:
      return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY:
      return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH:
      return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER:
      return "EGL_BAD_PARAMETER";
    default:
      return "EGL error";
  }
}

std::string egl_err() {
  std::ostringstream s;
  const EGLint e = eglGetError();
  s << egl_error_name(e) << " 0x" << std::hex << e;
  return s.str();
}

bool has_ext(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = std::strstr(list, name); p; p = std::strstr(p + 1, name))
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

template <typename F>
F egl_proc(const char* name) {
  return reinterpret_cast<F>(eglGetProcAddress(name));
}

const char* kHelp =
    " Needs libEGL (GLVND, Debian libegl1) with Mesa's EGL (libegl-mesa0, libgl1-mesa-dri) or "
    "a GPU driver's EGL; or use backend: raycast, or allow_fallback: true.";

GLuint compile(GLenum type, const char* src) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &src, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024] = {0};
    glGetShaderInfoLog(s, sizeof(log), nullptr, log);
    throw InputError(std::string("egl depth renderer: shader compile failed: ") + log);
  }
  return s;
}

const char* kVertex = R"(#version 450 core
layout(location = 0) in vec3 p;
uniform mat4 mvp;
void main() { gl_Position = mvp * vec4(p, 1.0); }
)";
const char* kFragment = R"(#version 450 core
uniform uint flag;
layout(location = 0) out uint o;
void main() { o = flag; }
)";

class EglRenderer final : public DepthRenderer {
 public:
  explicit EglRenderer(const DepthRendererOptions& o) : options_(o) {
    open_display();
    if (!eglBindAPI(EGL_OPENGL_API))
      throw InputError("egl depth renderer: eglBindAPI(EGL_OPENGL_API) failed (" + egl_err() +
                       ") on " + where_ + "." + kHelp);
    const EGLint cfg_attr[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                               EGL_OPENGL_BIT, EGL_NONE};
    EGLConfig cfg = nullptr;
    EGLint n = 0;
    if (!eglChooseConfig(dpy_, cfg_attr, &cfg, 1, &n) || n < 1)
      throw InputError(
          "egl depth renderer: no EGL config with EGL_PBUFFER_BIT and "
          "EGL_OPENGL_BIT on " +
          where_ + "." + kHelp);
    const EGLint ctx_attr[] = {EGL_CONTEXT_MAJOR_VERSION,
                               4,
                               EGL_CONTEXT_MINOR_VERSION,
                               5,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK,
                               EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                               EGL_NONE};
    ctx_ = eglCreateContext(dpy_, cfg, EGL_NO_CONTEXT, ctx_attr);
    if (ctx_ == EGL_NO_CONTEXT)
      throw InputError("egl depth renderer: cannot create an OpenGL 4.5 core context on " + where_ +
                       " (" + egl_err() + ")." + kHelp);
    make_current();
    renderer_ = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    const GLuint vs = compile(GL_VERTEX_SHADER, kVertex);
    const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragment);
    program_ = glCreateProgram();
    glAttachShader(program_, vs);
    glAttachShader(program_, fs);
    glLinkProgram(program_);
    glDeleteShader(vs);
    glDeleteShader(fs);
    GLint ok = 0;
    glGetProgramiv(program_, GL_LINK_STATUS, &ok);
    if (!ok) throw InputError("egl depth renderer: shader link failed");
    mvp_loc_ = glGetUniformLocation(program_, "mvp");
    flag_loc_ = glGetUniformLocation(program_, "flag");
    glGenFramebuffers(1, &fbo_);
    glGenRenderbuffers(1, &depth_rb_);
    glGenRenderbuffers(1, &flag_rb_);
    release();
  }

  ~EglRenderer() override {
    if (eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_)) {
      for (auto& [key, b] : buffers_) free_buffer(b);
      glDeleteFramebuffers(1, &fbo_);
      glDeleteRenderbuffers(1, &depth_rb_);
      glDeleteRenderbuffers(1, &flag_rb_);
      glDeleteProgram(program_);
      eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    }
    eglDestroyContext(dpy_, ctx_);
    // The display is process-wide and shared with other renderers: not terminated.
  }

  [[nodiscard]] std::string name() const override { return "egl"; }
  [[nodiscard]] std::string description() const override {
    return "OpenGL " + renderer_ + " via " + where_;
  }

  RenderedDepth render(const std::vector<RenderInstance>& scene, const CameraIntrinsics& k,
                       const Eigen::Isometry3d& T_base_camera) override {
    if (!k.valid()) throw InputError("egl depth renderer: invalid intrinsics");
    make_current();
    ensure_size(k.width, k.height);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glViewport(0, 0, k.width, k.height);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_GREATER);
    // The projection maps image rows downwards, which mirrors the screen: faces wound
    // counter-clockwise seen from outside arrive clockwise.
    glFrontFace(GL_CW);
    glCullFace(GL_BACK);
    bool culling = false;
    glDisable(GL_CULL_FACE);
    const GLfloat zero_depth = 0.0f;
    const GLuint zero_flag[4] = {0, 0, 0, 0};
    glClearBufferfv(GL_DEPTH, 0, &zero_depth);
    glClearBufferuiv(GL_COLOR, 0, zero_flag);
    glUseProgram(program_);
    const Eigen::Matrix4d PV = gl_projection(k, options_.near_m) * T_base_camera.inverse().matrix();
    bool any_flag = false;
    std::set<std::uint64_t> used;
    for (const RenderInstance& inst : scene) {
      const Buffer& b = buffer(inst);
      used.insert(inst.mesh_key);
      const Eigen::Matrix4f mvp = (PV * inst.T_base_mesh.matrix()).cast<float>();
      glUniformMatrix4fv(mvp_loc_, 1, GL_FALSE, mvp.data());  // Eigen: column-major
      glUniform1ui(flag_loc_, inst.no_return_level);
      any_flag = any_flag || inst.no_return_level != 0;
      const bool cull = options_.cull_back_faces && inst.mesh->closed_outward;
      if (cull != culling) {
        culling = cull;
        if (cull)
          glEnable(GL_CULL_FACE);
        else
          glDisable(GL_CULL_FACE);
      }
      glBindVertexArray(b.vao);
      glDrawElements(GL_TRIANGLES, b.count, GL_UNSIGNED_INT, nullptr);
    }
    glBindVertexArray(0);
    RenderedDepth out;
    out.depth = DepthImage(k.width, k.height);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, k.width, k.height, GL_DEPTH_COMPONENT, GL_FLOAT, out.depth.depth_m.data());
    out.no_return.assign(out.depth.depth_m.size(), 0);
    if (any_flag) {
      glReadBuffer(GL_COLOR_ATTACHMENT0);
      glReadPixels(0, 0, k.width, k.height, GL_RED_INTEGER, GL_UNSIGNED_BYTE, out.no_return.data());
    }
    const GLenum err = glGetError();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    // Meshes no longer drawn (shapes that left the world) give their buffers back.
    for (auto it = buffers_.begin(); it != buffers_.end();) {
      if (used.count(it->first) == 0) {
        free_buffer(it->second);
        it = buffers_.erase(it);
      } else {
        ++it;
      }
    }
    release();
    if (err != GL_NO_ERROR)
      throw std::runtime_error("egl depth renderer: OpenGL error " + std::to_string(err));
    const auto near = static_cast<float>(options_.near_m);
    const auto far = static_cast<float>(options_.far_m);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (float& d : out.depth.depth_m) {
      const float z = d > 0.0f ? near / d : nan;
      d = z <= far ? z : nan;
    }
    return out;
  }

 private:
  struct Buffer {
    GLuint vao = 0, vbo = 0, ebo = 0;
    GLsizei count = 0;
  };

  void open_display() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!client)
      throw InputError(
          "egl depth renderer: EGL has no client extensions (EGL 1.5 or "
          "EGL_EXT_client_extensions missing)." +
          std::string(kHelp));
    auto get_platform_display =
        egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
    if (!has_ext(client, "EGL_EXT_platform_base") || !get_platform_display)
      throw InputError(
          "egl depth renderer: EGL_EXT_platform_base is not supported (client "
          "extensions: " +
          std::string(client) + ")." + kHelp);
    std::string tried;
    auto try_display = [&](EGLenum platform, void* native, const std::string& label) {
      EGLDisplay d = get_platform_display(platform, native, nullptr);
      EGLint major = 0, minor = 0;
      if (d != EGL_NO_DISPLAY && eglInitialize(d, &major, &minor)) {
        dpy_ = d;
        where_ = label + ", EGL " + std::to_string(major) + "." + std::to_string(minor);
        return true;
      }
      tried += (tried.empty() ? "" : "; ") + label + ": " +
               (d == EGL_NO_DISPLAY ? "no display" : "eglInitialize failed") + " (" + egl_err() +
               ")";
      return false;
    };
    // Devices (EGL_EXT_device_enumeration + EGL_EXT_platform_device).
    std::vector<EGLDeviceEXT> devices;
    const bool device_platform = has_ext(client, "EGL_EXT_platform_device");
    auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
    auto device_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
    if (device_platform && query_devices) {
      EGLint n = 0;
      if (query_devices(0, nullptr, &n) && n > 0) {
        devices.resize(static_cast<std::size_t>(n));
        query_devices(n, devices.data(), &n);
        devices.resize(static_cast<std::size_t>(n));
      }
    }
    auto is_software = [&](EGLDeviceEXT dev) {
      const char* ext = device_string ? device_string(dev, EGL_EXTENSIONS) : nullptr;
      return has_ext(ext, "EGL_MESA_device_software");
    };
    auto device_label = [&](std::size_t i) {
      return "EGL device " + std::to_string(i) + (is_software(devices[i]) ? " (software)" : "");
    };
    const std::string& p = options_.egl_platform;
    if (p == "device") {
      if (!device_platform)
        throw InputError(
            "egl depth renderer: EGL_EXT_platform_device is not supported, so "
            "egl_platform: device cannot work." +
            std::string(kHelp));
      const int i = options_.egl_device < 0 ? 0 : options_.egl_device;
      if (static_cast<std::size_t>(i) >= devices.size())
        throw InputError("egl depth renderer: EGL device " + std::to_string(i) + " not found (" +
                         std::to_string(devices.size()) + " EGL device(s) enumerated)." + kHelp);
      if (try_display(EGL_PLATFORM_DEVICE_EXT, devices[static_cast<std::size_t>(i)],
                      device_label(static_cast<std::size_t>(i))))
        return;
    } else if (p == "surfaceless") {
      if (!has_ext(client, "EGL_MESA_platform_surfaceless"))
        throw InputError(
            "egl depth renderer: EGL_MESA_platform_surfaceless is not supported "
            "(Mesa's libegl-mesa0 missing?)." +
            std::string(kHelp));
      if (try_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "Mesa surfaceless"))
        return;
    } else if (p == "auto") {
      for (std::size_t i = 0; i < devices.size(); ++i)
        if (!is_software(devices[i]) &&
            try_display(EGL_PLATFORM_DEVICE_EXT, devices[i], device_label(i)))
          return;
      if (has_ext(client, "EGL_MESA_platform_surfaceless") &&
          try_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, "Mesa surfaceless"))
        return;
      for (std::size_t i = 0; i < devices.size(); ++i)
        if (is_software(devices[i]) &&
            try_display(EGL_PLATFORM_DEVICE_EXT, devices[i], device_label(i)))
          return;
      if (tried.empty()) tried = "no EGL device and no EGL_MESA_platform_surfaceless";
    } else {
      throw InputError("egl depth renderer: unknown egl_platform '" + p +
                       "' (expected auto, device or surfaceless)");
    }
    throw InputError("egl depth renderer: no EGL display could be opened (" + tried + ")." + kHelp);
  }

  void make_current() {
    if (eglGetCurrentContext() == ctx_) return;
    if (!eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, ctx_))
      throw InputError(
          "egl depth renderer: cannot make the context current without a surface "
          "(EGL_KHR_surfaceless_context) on " +
          where_ + " (" + egl_err() + ")");
  }
  void release() { eglMakeCurrent(dpy_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

  void ensure_size(int w, int h) {
    if (w == width_ && h == height_) return;
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT32F, w, h);
    glBindRenderbuffer(GL_RENDERBUFFER, flag_rb_);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_R8UI, w, h);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb_);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, flag_rb_);
    const GLenum draw = GL_COLOR_ATTACHMENT0;
    glDrawBuffers(1, &draw);
    const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    if (status != GL_FRAMEBUFFER_COMPLETE)
      throw InputError("egl depth renderer: framebuffer incomplete (status " +
                       std::to_string(status) + ") on " + renderer_);
    width_ = w;
    height_ = h;
  }

  const Buffer& buffer(const RenderInstance& inst) {
    auto it = buffers_.find(inst.mesh_key);
    if (it != buffers_.end()) return it->second;
    Buffer b;
    const RenderMesh& m = *inst.mesh;
    glGenVertexArrays(1, &b.vao);
    glGenBuffers(1, &b.vbo);
    glGenBuffers(1, &b.ebo);
    glBindVertexArray(b.vao);
    glBindBuffer(GL_ARRAY_BUFFER, b.vbo);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(m.vertices.size() * sizeof(float) * 3),
                 m.vertices.data(), GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, b.ebo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                 static_cast<GLsizeiptr>(m.triangles.size() * sizeof(std::uint32_t) * 3),
                 m.triangles.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 3 * sizeof(float), nullptr);
    glBindVertexArray(0);
    b.count = static_cast<GLsizei>(m.triangles.size() * 3);
    return buffers_.emplace(inst.mesh_key, b).first->second;
  }

  static void free_buffer(Buffer& b) {
    glDeleteBuffers(1, &b.vbo);
    glDeleteBuffers(1, &b.ebo);
    glDeleteVertexArrays(1, &b.vao);
  }

  DepthRendererOptions options_;
  EGLDisplay dpy_ = EGL_NO_DISPLAY;
  EGLContext ctx_ = EGL_NO_CONTEXT;
  std::string where_, renderer_;
  GLuint program_ = 0, fbo_ = 0, depth_rb_ = 0, flag_rb_ = 0;
  GLint mvp_loc_ = -1, flag_loc_ = -1;
  int width_ = 0, height_ = 0;
  std::map<std::uint64_t, Buffer> buffers_;
};

}  // namespace

std::unique_ptr<DepthRenderer> make_egl_renderer(const DepthRendererOptions& options) {
  return std::make_unique<EglRenderer>(options);
}

}  // namespace ggtwin::sim::detail
