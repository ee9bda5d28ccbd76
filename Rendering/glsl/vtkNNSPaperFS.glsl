//VTK::System::Dec
//VTK::Output::Dec
//VTK::Defines::Dec
// Section "Volume Rendering": LINEAR (NNS_OPACITY 0) interpolates the opacity
// (Shirley-Tuckman); TEXTURE (1) looks 1 - exp(-u) up with u = tau l (1-D table, constant tau)
// or 1 - exp(-tau l) with the interpolated tau and l (2-D table); EXACT (2) takes the
// exponential per fragment.
in vec3 fColor;
in vec3 fOpacity; // LINEAR: (alpha, -, -); TEXTURE and EXACT: (tau, l, tau constant)
#if NNS_OPACITY == 1
// Declared only when used: an unused sampler left on a unit holding a depth texture
// makes the draw invalid on some drivers.
uniform sampler2D table1D;
uniform sampler2D table2D;
uniform vec4 tableScales; // range of u, of tau, of l; unused
uniform vec2 tableSizes;  // entries of the 1-D table, of the 2-D table per axis
// Table entry t holds the value at x = R t / (1 - t): the whole half-line is covered.
float warp(float x, float range) { return x / (x + range); }
float texel(float t, float size) { return (t * (size - 1.0) + 0.5) / size; }
#endif
void main()
{
  float alpha;
#if NNS_OPACITY == 0
  alpha = fOpacity.x;
#elif NNS_OPACITY == 1
  if (fOpacity.z > 0.5)
  {
    float t = warp(max(fOpacity.x * fOpacity.y, 0.0), tableScales.x);
    alpha = texture(table1D, vec2(texel(t, tableSizes.x), 0.5)).r;
  }
  else
  {
    float s = warp(max(fOpacity.x, 0.0), tableScales.y);
    float t = warp(max(fOpacity.y, 0.0), tableScales.z);
    alpha = texture(table2D, vec2(texel(s, tableSizes.y), texel(t, tableSizes.y))).r;
  }
#else
  alpha = 1.0 - exp(-max(fOpacity.x * fOpacity.y, 0.0));
#endif
  if (alpha <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = vec4(fColor, alpha);
}
