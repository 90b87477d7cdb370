
// ---- vtkBlinnPhongPass: Face frequency (after the model) ----
// A triangle's centroid c and unit face normal fn (VC), fn turned towards the eye; returns
// whether the triangle is seen from its back. Used by the geometry shader and, without one, by
// the fragment shader with the same arithmetic.
bool bpFaceGeometry(vec3 p0, vec3 p1, vec3 p2, out vec3 c, out vec3 fn)
{
  c = (p0 + p1 + p2) / 3.0;
  fn = cross(p1 - p0, p2 - p0);
  float l2 = dot(fn, fn);
  fn = l2 > 0.0 ? fn * inversesqrt(l2) : bpViewDirection(c, vec3(0.0, 0.0, 1.0));
  bool back = cameraParallel == 1 ? fn.z < 0.0 : dot(fn, c) > 0.0;
  if (back)
  {
    fn = -fn;
  }
  return back;
}
#ifdef BP_FACE_BUFFERS
// The drawn triangles' own buffers (vtkBlinnPhongFaceBuffers): the index buffer of this draw
// and the mapper's vertexMC (and scalarColor) VBOs.
uniform usamplerBuffer bpFaceIndices;
uniform samplerBuffer bpFacePositions;
// The mapper's index of vertex k (0..2) of triangle t of this draw.
int bpFaceIndex(int t, int k)
{
  return int(texelFetch(bpFaceIndices, 3 * t + k).r);
}
// Vertex k of triangle t in view coordinates, as the vertex shader computes vertexVCVSOutput.
vec3 bpFaceVertexVC(int t, int k)
{
  return (MCVCMatrix * vec4(texelFetch(bpFacePositions, bpFaceIndex(t, k)).xyz, 1.0)).xyz;
}
#ifdef BP_FACE_COLORS
uniform samplerBuffer bpFaceColors;
// The mean of triangle t's vertex colours.
vec4 bpFaceColor(int t)
{
  return (texelFetch(bpFaceColors, bpFaceIndex(t, 0)) + texelFetch(bpFaceColors, bpFaceIndex(t, 1)) +
           texelFetch(bpFaceColors, bpFaceIndex(t, 2))) / 3.0;
}
#endif
#endif
