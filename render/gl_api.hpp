#pragma once
// The OpenGL and OSMesa entry points the renderer uses, loaded from libOSMesa on first
// use. The program does not link OSMesa: a run that draws nothing never loads it (nor
// the LLVM it brings, tens of megabytes and a noticeable start-up), and a
// machine without OSMesa still runs simulations with --no-render.

#include <GL/gl.h>
#include <GL/osmesa.h>

namespace protean::render::gl {

struct Api {
  // OSMesa
  OSMesaContext (*CreateContextAttribs)(const int*, OSMesaContext);
  GLboolean (*MakeCurrent)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  void (*DestroyContext)(OSMesaContext);
  // State
  void (*Viewport)(GLint, GLint, GLsizei, GLsizei);
  void (*ClearColor)(GLclampf, GLclampf, GLclampf, GLclampf);
  void (*Clear)(GLbitfield);
  void (*Enable)(GLenum);
  void (*Disable)(GLenum);
  void (*BlendFunc)(GLenum, GLenum);
  void (*DepthMask)(GLboolean);
  void (*LineWidth)(GLfloat);
  void (*Finish)();
  // Matrices
  void (*MatrixMode)(GLenum);
  void (*LoadIdentity)();
  void (*LoadMatrixd)(const GLdouble*);
  void (*Ortho)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
  // Lighting
  void (*Lightfv)(GLenum, GLenum, const GLfloat*);
  void (*LightModeli)(GLenum, GLint);
  void (*LightModelfv)(GLenum, const GLfloat*);
  void (*ColorMaterial)(GLenum, GLenum);
  // Geometry
  void (*Begin)(GLenum);
  void (*End)();
  void (*Vertex3d)(GLdouble, GLdouble, GLdouble);
  void (*Normal3d)(GLdouble, GLdouble, GLdouble);
  void (*Color4fv)(const GLfloat*);
  void (*EnableClientState)(GLenum);
  void (*DisableClientState)(GLenum);
  void (*VertexPointer)(GLint, GLenum, GLsizei, const void*);
  void (*ColorPointer)(GLint, GLenum, GLsizei, const void*);
  void (*DrawArrays)(GLenum, GLint, GLsizei);
};

/// The entry points, loading libOSMesa the first time (thread-safe). Throws
/// std::runtime_error naming the library and the package to install when it is missing.
const Api& api();

}  // namespace protean::render::gl
