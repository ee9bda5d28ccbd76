//VTK::System::Dec
//VTK::Output::Dec
//VTK::Defines::Dec
// Section "Volume Rendering": LINEAR (NNS_OPACITY 0) interpolates the opacity
// (Shirley-Tuckman); TEXTURE (1) looks 1 - exp(-u) up in a 1-D table, u = tau l, the
// product of the interpolated tau and l: the value the paper's 2-D table of (tau, l) holds,
// from a table small enough to stay in cache (a software rasteriser such as llvmpipe pays
// for every miss); EXACT (2) takes the exponential per fragment.
in vec3 fColor;
in vec2 fOpacity; // LINEAR: (alpha, -); TEXTURE and EXACT: (tau, l)
#if NNS_OPACITY == 1
// Declared only when used: an unused sampler left on a unit holding a depth texture
// makes the draw invalid on some drivers.
uniform sampler2D table1D;
uniform float tableRange; // the optical depth u at the middle of the table
uniform float tableSize;  // its entries
// Table entry t holds the value at u = R t / (1 - t): the whole half-line is covered.
float warp(float x, float range) { return x / (x + range); }
float texel(float t, float size) { return (t * (size - 1.0) + 0.5) / size; }
#endif
void main()
{
  float alpha;
#if NNS_OPACITY == 0
  alpha = fOpacity.x;
#elif NNS_OPACITY == 1
  float t = warp(max(fOpacity.x * fOpacity.y, 0.0), tableRange);
  alpha = texture(table1D, vec2(texel(t, tableSize), 0.5)).r;
#else
  alpha = 1.0 - exp(-max(fOpacity.x * fOpacity.y, 0.0));
#endif
  if (alpha <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = vec4(fColor, alpha);
}
