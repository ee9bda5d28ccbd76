//VTK::System::Dec
// Beyond the paper: the front and back colour and extinction and the front and back points
// are interpolated perspective-correctly (attributes over w and 1 / w, linear in screen
// space, divided per fragment) and the segment integral of vtkNNSRayIntegral.h is evaluated
// per fragment.  PRE_INTEGRATED_COLOR adds the scalars (the Scalars tags).
in vec4 vertexClip;
in vec4 vertexFront;    // colour, tau of the front point, over its w
in vec4 vertexBack;     // the same at the back point
in vec3 vertexFrontEye; // eye coordinates of the front point, over its w
in vec3 vertexBackEye;
in vec2 vertexInverseW; // 1 / w at the front and the back
//VTK::Scalars::Dec
out vec4 fFront;
out vec4 fBack;
out vec3 fFrontEye;
out vec3 fBackEye;
out vec2 fInverseW;
void main()
{
  fFront = vertexFront;
  fBack = vertexBack;
  fFrontEye = vertexFrontEye;
  fBackEye = vertexBackEye;
  fInverseW = vertexInverseW;
  //VTK::Scalars::Impl
  gl_Position = vertexClip;
}
