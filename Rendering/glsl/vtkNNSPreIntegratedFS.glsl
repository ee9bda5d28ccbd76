//VTK::System::Dec
//VTK::Output::Dec
//VTK::Defines::Dec
// PRE_INTEGRATED_COLOR: the vertex shader of vtkNNSFragmentVS.glsl, with the front and back
// scalars (in the node table's units) and the piece of the tetrahedron's lowest scalar.  The
// segment from the entry scalar to the exit scalar is cut at every node of the table that it
// crosses; in each piece colour and extinction are linear in the ray parameter (both transfer
// functions are linear in the scalar there, and the scalar is linear along the ray), so each
// piece's emission and absorption is the exact Williams-Max integral of vtkNNSRayIntegral.h;
// pieces are composited front to back.  The table is in uniform arrays (on llvmpipe far
// cheaper to read than a texture): per node its scalar (four to a vec4) and its RGB and
// extinction; two nodes at one scalar make a jump.  NNS_NODES, the arrays' size, is a power of
// two.
in vec4 fFront;
in vec4 fBack;
in vec3 fFrontEye;
in vec3 fBackEye;
in vec2 fInverseW;
// Front and back scalar over their w; 2 + the piece holding the tetrahedron's lowest scalar.
in vec3 fScalars;
uniform vec4 nodeValues[NNS_NODES];
uniform vec4 nodeScalars[NNS_NODES / 4];
uniform int nodeCount;
// The parameter where f(x) = a x + b x^2 reaches the depth p (f increasing on [0, 1]).
float depthToParameter(float a, float b, float p)
{
  return 2.0 * p / max(a + sqrt(max(0.0, a * a + 4.0 * b * p)), 1e-30);
}
// The Williams-Max weights of the entry and exit values of a piece whose optical depth from
// the entry is f(x) = a x + b x^2, b = (d - a) / 2: 1 - zeta and zeta - T with zeta the mean
// transmittance, as in vtkNNSRayIntegral.h.  Straight-line code (llvmpipe runs every branch and
// loop of a shader for all fragments, so fewer operations beat branches for special cases):
// zeta by Simpson's rule on 8 intervals up to the depth 8 (the rest, below e^-8, left out),
// the integrand at equally spaced points from two exponentials by the recurrence
// e^-f(x + h) = e^-f(x) e^-(a h + b h^2) e^-(2 b h^2 x / h); relative error below 6e-3 on
// the thickest pieces, 2e-6 on pieces of optical depth 1 or less.
vec2 pieceWeights(float a, float d)
{
  float depth = 0.5 * (a + d);
  float b = 0.5 * (d - a);
  float xEnd = depth > 8.0 ? depthToParameter(a, b, 8.0) : 1.0;
  float h = 0.125 * xEnd;
  float step = exp(-(a * h + b * h * h));
  float bend = exp(-2.0 * b * h * h);
  float value = 1.0;
  float sum = 1.0;
  for (int i = 1; i <= 8; ++i)
  {
    value *= step;
    step *= bend;
    sum += (i == 8 ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) * value;
  }
  float zeta = sum * h / 3.0;
  float transmittance = exp(-depth);
  vec2 thick = vec2(max(0.0, 1.0 - zeta), max(0.0, zeta - transmittance));
  return depth < 1e-3 ? vec2(2.0 * a + d, a + 2.0 * d) / 6.0 : thick;
}
float nodeScalar(int k)
{
  int i = clamp(k, 0, nodeCount - 1);
  return nodeScalars[i / 4][i % 4];
}
vec4 nodeValue(int k)
{
  return nodeValues[clamp(k, 0, nodeCount - 1)];
}
// Piece k runs from node k to node k + 1; piece -1 and piece nodeCount - 1 extend the end
// values to all scalars beyond the table.
float pieceLow(int k) { return k < 0 ? -3.0e38 : nodeScalar(k); }
float pieceHigh(int k) { return k + 1 >= nodeCount ? 3.0e38 : nodeScalar(k + 1); }
// k: the piece holding the tetrahedron's lowest scalar (found on the CPU).
vec4 walkSegment(int k)
{
  float sFront = fScalars.x / fInverseW.x;
  float sBack = fScalars.y / fInverseW.y;
  float l = distance(fFrontEye / fInverseW.x, fBackEye / fInverseW.y);
  bool up = sBack >= sFront;
  // The piece holding the entry, on the side the scalar moves to (at a jump: past it).
  // Up: the last node at or below sFront; down: the last one below it (k starts at or below
  // both, but for down where sFront is k's own scalar).
  if (!up && k >= 0 && nodeScalar(k) >= sFront)
  {
    k = -1;
  }
  while (k + 1 < nodeCount && (up ? nodeScalar(k + 1) <= sFront : nodeScalar(k + 1) < sFront))
  {
    ++k;
  }
  float span = sBack - sFront;
  vec3 color = vec3(0.0);
  float transmittance = 1.0;
  float x0 = 0.0;
  float s0 = sFront;
  // Each piece shares a node with the one before: one scalar and one value fetched per piece.
  float low = pieceLow(k);
  float high = pieceHigh(k);
  vec4 lowValue = nodeValue(k);
  vec4 highValue = nodeValue(k + 1);
  for (int step = 0; step <= nodeCount; ++step)
  {
    float edge = up ? high : low;
    bool last = up ? edge >= sBack : edge <= sBack;
    float x1 = last ? 1.0 : clamp((edge - sFront) / span, x0, 1.0);
    float s1 = last ? sBack : edge;
    if (x1 > x0)
    {
      float width = high - low;
      bool inner = k >= 0 && k + 1 < nodeCount && width > 0.0;
      vec4 v0 = inner ? mix(lowValue, highValue, clamp((s0 - low) / width, 0.0, 1.0)) : lowValue;
      vec4 v1 = inner ? mix(lowValue, highValue, clamp((s1 - low) / width, 0.0, 1.0)) : lowValue;
      float length = (x1 - x0) * l;
      float a = max(v0.a, 0.0) * length;
      float d = max(v1.a, 0.0) * length;
      vec2 w = pieceWeights(a, d);
      color += transmittance * (w.x * v0.rgb + w.y * v1.rgb);
      transmittance *= exp(-0.5 * (a + d));
    }
    if (last)
    {
      break;
    }
    x0 = x1;
    s0 = edge;
    // The next node along: its scalar and value (two fetches).
    k += up ? 1 : -1;
    int next = up ? k + 1 : k;
    float nextScalar = next < 0 ? -3.0e38 : (next >= nodeCount ? 3.0e38 : nodeScalar(next));
    vec4 nextValue = nodeValue(next);
    float oldLow = low;
    vec4 oldLowValue = lowValue;
    low = up ? high : nextScalar;
    high = up ? nextScalar : oldLow;
    lowValue = up ? highValue : nextValue;
    highValue = up ? nextValue : oldLowValue;
  }
  float alpha = 1.0 - transmittance;
  return alpha > 0.0 ? vec4(color / alpha, alpha) : vec4(0.0);
}
void main()
{
  vec4 segment = walkSegment(int(floor(fScalars.z + 0.5)) - 2);
  if (segment.a <= 0.0)
  {
    discard;
  }
  gl_FragData[0] = segment;
}
