// SPDX-License-Identifier: BSD-3-Clause
// The mapper puts back the OpenGL state it changes.  After one ordinary render, the
// mapper is called directly with the caller's state set each way (depth test, depth mask,
// culling and blending on and off, two blend functions), for every colour and opacity method:
// the state read back from OpenGL itself (glIsEnabled, glGetBooleanv, glGetIntegerv) and from
// vtkOpenGLState's cache must be what was set, the framebuffer bindings too, with no GL error.
#include "vtkNNSProjectedTetrahedraMapper.h"

#include "NNSRenderScenes.h"
#include "NNSTestCheck.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVolume.h"
#if __has_include("vtk_glad.h")
#include "vtk_glad.h" // VTK 9.4 and later load OpenGL through glad
#else
#include "vtk_glew.h"
#endif

#include <array>
#include <cstdio>
#include <string>

using nnstest::Check;

namespace
{
// What the caller had: the four switches and the blend function (src RGB, dst RGB, src A,
// dst A).
struct GLSettings
{
  bool DepthTest, DepthMask, CullFace, Blend;
  std::array<GLint, 4> BlendFunction;
};

void Apply(vtkOpenGLState* state, const GLSettings& s)
{
  state->SetEnumState(GL_DEPTH_TEST, s.DepthTest);
  state->SetEnumState(GL_CULL_FACE, s.CullFace);
  state->SetEnumState(GL_BLEND, s.Blend);
  state->vtkglDepthMask(s.DepthMask ? GL_TRUE : GL_FALSE);
  state->vtkglBlendFuncSeparate(
    s.BlendFunction[0], s.BlendFunction[1], s.BlendFunction[2], s.BlendFunction[3]);
}

// The state as OpenGL has it, not as vtkOpenGLState remembers it.
GLSettings ReadBack()
{
  GLSettings s;
  s.DepthTest = glIsEnabled(GL_DEPTH_TEST) == GL_TRUE;
  s.CullFace = glIsEnabled(GL_CULL_FACE) == GL_TRUE;
  s.Blend = glIsEnabled(GL_BLEND) == GL_TRUE;
  GLboolean mask = GL_FALSE;
  glGetBooleanv(GL_DEPTH_WRITEMASK, &mask);
  s.DepthMask = mask == GL_TRUE;
  glGetIntegerv(GL_BLEND_SRC_RGB, &s.BlendFunction[0]);
  glGetIntegerv(GL_BLEND_DST_RGB, &s.BlendFunction[1]);
  glGetIntegerv(GL_BLEND_SRC_ALPHA, &s.BlendFunction[2]);
  glGetIntegerv(GL_BLEND_DST_ALPHA, &s.BlendFunction[3]);
  return s;
}

void Compare(
  const GLSettings& want, const GLSettings& got, vtkOpenGLState* state, const std::string& label)
{
  Check(got.DepthTest == want.DepthTest, label + ": depth test as before");
  Check(got.DepthMask == want.DepthMask, label + ": depth mask as before");
  Check(got.CullFace == want.CullFace, label + ": culling as before");
  Check(got.Blend == want.Blend, label + ": blending as before");
  Check(got.BlendFunction == want.BlendFunction, label + ": blend function as before");
  // vtkOpenGLState's cache must agree with OpenGL, or VTK's next change is skipped.
  Check(state->GetEnumState(GL_DEPTH_TEST) == want.DepthTest, label + ": cached depth test");
  Check(state->GetEnumState(GL_CULL_FACE) == want.CullFace, label + ": cached culling");
  Check(state->GetEnumState(GL_BLEND) == want.Blend, label + ": cached blending");
  GLboolean cachedMask = GL_FALSE;
  state->vtkglGetBooleanv(GL_DEPTH_WRITEMASK, &cachedMask);
  Check((cachedMask == GL_TRUE) == want.DepthMask, label + ": cached depth mask");
}
}

int TestNNSGLState(int, char*[])
{
  vtkNew<vtkNNSProjectedTetrahedraMapper> mapper;
  auto grid = nnsrenderscenes::CubeArray(3);
  auto property = nnsrenderscenes::MakeProperty(
    nnsrenderscenes::SmoothColors(), nnsrenderscenes::LinearOpacity(0.2, 0.9), 1.0);
  vtkNew<vtkCamera> camera;
  camera->SetPosition(7, -4, 5);
  camera->SetViewUp(0, 0, 1);
  mapper->SetInputData(grid);
  vtkNew<vtkVolume> volume;
  volume->SetMapper(mapper);
  volume->SetProperty(property);
  vtkNew<vtkRenderer> renderer;
  renderer->AddVolume(volume);
  renderer->SetActiveCamera(camera);
  renderer->ResetCamera();
  vtkNew<vtkRenderWindow> window;
  window->SetSize(96, 96);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->Render();
  auto* glWindow = vtkOpenGLRenderWindow::SafeDownCast(window);
  if (!glWindow)
  {
    std::printf("FAILED: not an OpenGL render window\n");
    return EXIT_FAILURE;
  }
  vtkOpenGLState* state = glWindow->GetState();

  const GLSettings settings[] = {
    { true, true, false, true, { GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ZERO } },
    { false, false, true, false, { GL_ONE, GL_ZERO, GL_ONE, GL_ZERO } },
    { true, false, true, true, { GL_ONE, GL_ONE, GL_ZERO, GL_ONE } },
  };
  int drawn = 0;
  for (int color = 0; color < 4; ++color)
  {
    for (int opacity = 0; opacity < 3; ++opacity)
    {
      mapper->SetColorMethod(color);
      mapper->SetOpacityMethod(opacity);
      for (const GLSettings& s : settings)
      {
        const std::string label = std::string(mapper->GetColorMethodAsString()) + ", " +
          mapper->GetOpacityMethodAsString() + ", depth test " + (s.DepthTest ? "on" : "off") +
          ", depth mask " + (s.DepthMask ? "on" : "off");
        glWindow->MakeCurrent();
        state->PushFramebufferBindings();
        glWindow->GetRenderFramebuffer()->Bind();
        while (glGetError() != GL_NO_ERROR)
        {
        }
        Apply(state, s);
        GLint drawBefore = 0, readBefore = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawBefore);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readBefore);
        mapper->Render(renderer, volume);
        drawn += mapper->GetNumberOfRenderedTetrahedra() > 0 ? 1 : 0;
        const GLenum error = glGetError();
        Check(
          error == GL_NO_ERROR, label + ": no OpenGL error (got " + std::to_string(error) + ")");
        GLint drawAfter = 0, readAfter = 0;
        glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &drawAfter);
        glGetIntegerv(GL_READ_FRAMEBUFFER_BINDING, &readAfter);
        Check(drawAfter == drawBefore && readAfter == readBefore,
          label + ": framebuffer bindings as before");
        Compare(s, ReadBack(), state, label);
        state->PopFramebufferBindings();
      }
    }
  }
  // The checks above mean something only if the mapper drew each time.
  Check(drawn == 4 * 3 * 3, "the mapper drew tetrahedra in every call");
  std::printf("%d direct renders checked\n", drawn);
  return nnstest::Result();
}
