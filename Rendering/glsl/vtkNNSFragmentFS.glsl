//VTK::System::Dec
//VTK::Output::Dec
//VTK::Defines::Dec
// PER_FRAGMENT_COLOR: the segment integral of vtkNNSRayIntegral.h per fragment.
in vec4 fFront;
in vec4 fBack;
in vec3 fFrontEye;
in vec3 fBackEye;
in vec2 fInverseW;
//VTK::AverageTransparency::Impl
//VTK::LinearSegment::Impl
void main()
{
  vec4 segment = linearSegment();
  if (segment.a <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = segment;
}
