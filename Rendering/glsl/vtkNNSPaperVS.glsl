//VTK::System::Dec
// The paper's methods (Stein, Becker and Max 1994, "Volume Rendering"): per vertex a colour
// and the opacity terms, interpolated in screen space.  The thick vertex's position is its
// front point A0, so fragments are depth tested against opaque geometry at the front of the
// volume, as with VTK's mapper.  The thick vertex's values are found in space
// (perspective-correct); across a triangle the ray-segment quantities (thickness, mean
// extinction, segment colour) are interpolated in screen space: they belong to the ray, not to
// a surface, and the exactness test measures this closer to the exact integral than
// interpolating them over the front surface.
in vec4 vertexClip;
in vec3 vertexColor;
in vec2 vertexOpacity;
out vec3 fColor;
out vec2 fOpacity;
void main()
{
  fColor = vertexColor;
  fOpacity = vertexOpacity;
  gl_Position = vertexClip;
}
