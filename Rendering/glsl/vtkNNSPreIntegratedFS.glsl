//VTK::System::Dec
//VTK::Output::Dec
//VTK::Defines::Dec
// PRE_INTEGRATED_COLOR: the vertex shader of vtkNNSFragmentVS.glsl, with the front and back
// scalars in the node table's units ([0, 1]).  The segment of the pixel's ray from the entry
// scalar sf to the exit scalar sb, of length l, is looked up in the tables of
// vtkNNSSegmentTable.h, in constant time whatever the transfer functions:
// - the opacity from the optical depth l (T(sb) - T(sf)) / (sb - sf), T the integral of the
//   extinction, interpolated linearly between its entries (exact for the piecewise-linear
//   extinction up to that interpolation); T is held as a high and a low float and the step
//   to the next entry, so that the difference of two nearby values keeps its digits;
// - the colour from the premultiplied colour and opacity of (sf, sb) in the layer of
//   kappa = l / |sb - sf| nearest in log kappa, filtered bilinearly: their ratio is the
//   colour weighted by opacity.  (Bilinear filtering within one layer costs llvmpipe half
//   of the trilinear filtering across two, for a colour that changes little between layers.)
in vec4 fFront;
in vec4 fBack;
in vec3 fFrontEye;
in vec3 fBackEye;
in vec2 fInverseW;
in vec2 fScalars; // front and back scalar over their w
uniform sampler2D segmentColors;
uniform sampler2D segmentDepths;
// Scalar entries of a colour layer per axis, kappa layers, layers to a row of tiles, entries
// of T.
uniform vec4 segmentSizes;
uniform vec2 segmentKappa; // log kappa of the first layer, 1 / (the layers' log kappa range)
// T at s in two parts (x + y is T), and the rate of T in the entry holding s.
vec3 depthAt(float s)
{
  float x = clamp(s, 0.0, 1.0) * (segmentSizes.w - 1.0);
  float i = min(floor(x), segmentSizes.w - 2.0);
  vec4 entry = texelFetch(segmentDepths, ivec2(int(i), 0), 0);
  return vec3(entry.x, entry.y + (x - i) * entry.z, entry.z * (segmentSizes.w - 1.0));
}
// Premultiplied colour and opacity of (front, back) in layer `layer` of the tiles.
vec4 segmentColor(float front, float back, float layer)
{
  float n = segmentSizes.x;
  float columns = segmentSizes.z;
  float rows = ceil(segmentSizes.y / columns);
  float row = floor(layer / columns);
  vec2 texel = vec2(layer - row * columns, row) * n +
    vec2(clamp(front, 0.0, 1.0), clamp(back, 0.0, 1.0)) * (n - 1.0) + 0.5;
  return texture(segmentColors, texel / (n * vec2(columns, rows)));
}
void main()
{
  float sFront = fScalars.x / fInverseW.x;
  float sBack = fScalars.y / fInverseW.y;
  float l = distance(fFrontEye / fInverseW.x, fBackEye / fInverseW.y);
  float span = sBack - sFront;
  vec3 front = depthAt(sFront);
  vec3 back = depthAt(sBack);
  float rise = (back.x - front.x) + (back.y - front.y);
  float meanTau = abs(span) > 1e-7 ? rise / span : front.z;
  float alpha = 1.0 - exp(-max(meanTau, 0.0) * l);
  if (alpha <= 0.0)
  {
    discard;
  }
  float logKappa = log(max(l, 1e-30) / max(abs(span), 1e-30));
  float layer = floor(clamp((logKappa - segmentKappa.x) * segmentKappa.y, 0.0, 1.0) *
      (segmentSizes.y - 1.0) + 0.5);
  vec4 weighted = segmentColor(sFront, sBack, layer);
  vec3 color = weighted.a > 0.0 ? weighted.rgb / weighted.a : vec3(0.0);
  gl_FragData[0] = vec4(color, alpha);
}
