#include "render/gl_api.hpp"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace protean::render::gl {

namespace {

Api load() {
  void* library = nullptr;
  std::string tried;
  for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"}) {
    library = dlopen(name, RTLD_NOW | RTLD_LOCAL);
    if (library != nullptr) break;
    tried += std::string(tried.empty() ? "" : "; ") + dlerror();
  }
  if (library == nullptr) {
    throw std::runtime_error("cannot load OSMesa for rendering (" + tried +
                             "); install Debian's libosmesa6, or run with --no-render");
  }
  // Kept loaded for the life of the process: contexts may be made at any time.
  auto symbol = [library](auto& slot, const char* name) {
    void* address = dlsym(library, name);
    if (address == nullptr) throw std::runtime_error(std::string("OSMesa has no ") + name);
    slot = reinterpret_cast<std::remove_reference_t<decltype(slot)>>(address);
  };
  Api a{};
  symbol(a.CreateContextAttribs, "OSMesaCreateContextAttribs");
  symbol(a.MakeCurrent, "OSMesaMakeCurrent");
  symbol(a.DestroyContext, "OSMesaDestroyContext");
  symbol(a.Viewport, "glViewport");
  symbol(a.ClearColor, "glClearColor");
  symbol(a.Clear, "glClear");
  symbol(a.Enable, "glEnable");
  symbol(a.Disable, "glDisable");
  symbol(a.BlendFunc, "glBlendFunc");
  symbol(a.DepthMask, "glDepthMask");
  symbol(a.LineWidth, "glLineWidth");
  symbol(a.Finish, "glFinish");
  symbol(a.MatrixMode, "glMatrixMode");
  symbol(a.LoadIdentity, "glLoadIdentity");
  symbol(a.LoadMatrixd, "glLoadMatrixd");
  symbol(a.Ortho, "glOrtho");
  symbol(a.Lightfv, "glLightfv");
  symbol(a.LightModeli, "glLightModeli");
  symbol(a.LightModelfv, "glLightModelfv");
  symbol(a.ColorMaterial, "glColorMaterial");
  symbol(a.Begin, "glBegin");
  symbol(a.End, "glEnd");
  symbol(a.Vertex3d, "glVertex3d");
  symbol(a.Normal3d, "glNormal3d");
  symbol(a.Color4fv, "glColor4fv");
  symbol(a.EnableClientState, "glEnableClientState");
  symbol(a.DisableClientState, "glDisableClientState");
  symbol(a.VertexPointer, "glVertexPointer");
  symbol(a.ColorPointer, "glColorPointer");
  symbol(a.DrawArrays, "glDrawArrays");
  return a;
}

}  // namespace

const Api& api() {
  static const Api loaded = load();
  return loaded;
}

}  // namespace protean::render::gl
