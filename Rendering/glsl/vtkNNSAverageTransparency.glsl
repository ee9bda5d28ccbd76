// zeta = (1/l) int T over pieces of the segment where the optical depth from the front
// rises by at most 2 (4-point Gauss-Legendre each), as in vtkNNSRayIntegral.h; past an
// optical depth of 16 the rest is below float precision.
float averageTransparency(float a, float d)
{
  float b = 0.5 * (d - a);
  float c = 0.5 * (a + d);
  if (abs(b) <= 1e-6 * (1.0 + c))
  {
    return (1.0 - exp(-c)) / c;
  }
  float nodes[2] = float[2](0.3399810436, 0.8611363116);
  float weights[2] = float[2](0.6521451549, 0.3478548451);
  float last = min(c, 16.0);
  int pieces = max(1, int(ceil(last / 2.0)));
  float sum = 0.0;
  float x0 = 0.0;
  for (int k = 1; k <= 8; ++k)
  {
    if (k > pieces)
    {
      break;
    }
    float p = last * float(k) / float(pieces);
    float x1 = (k == pieces && last == c) ? 1.0 : 2.0 * p / (a + sqrt(max(0.0, a * a + 4.0 * b * p)));
    float width = 0.5 * (x1 - x0);
    float middle = 0.5 * (x1 + x0);
    for (int i = 0; i < 2; ++i)
    {
      float xm = middle - width * nodes[i];
      float xp = middle + width * nodes[i];
      sum += width * weights[i] * (exp(-(a * xm + b * xm * xm)) + exp(-(a * xp + b * xp * xp)));
    }
    x0 = x1;
  }
  return sum;
}
