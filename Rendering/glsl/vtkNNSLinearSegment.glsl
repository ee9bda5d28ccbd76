vec4 linearSegment()
{
  vec4 front = fFront / fInverseW.x;
  vec4 back = fBack / fInverseW.y;
  float l = distance(fFrontEye / fInverseW.x, fBackEye / fInverseW.y);
  float a = max(front.w, 0.0) * l;
  float d = max(back.w, 0.0) * l;
  float depth = 0.5 * (a + d);
  float alpha = 1.0 - exp(-depth);
  if (alpha <= 0.0)
  {
    return vec4(0.0);
  }
  float w0;
  float w1;
  if (depth < 1e-3)
  {
    w0 = 2.0 * a + d;
    w1 = a + 2.0 * d;
  }
  else
  {
    float zeta = averageTransparency(a, d);
    w0 = max(0.0, 1.0 - zeta);
    w1 = max(0.0, zeta - exp(-depth));
  }
  vec3 color = (w0 + w1) > 0.0 ? (w0 * front.rgb + w1 * back.rgb) / (w0 + w1) : front.rgb;
  return vec4(color, alpha);
}
