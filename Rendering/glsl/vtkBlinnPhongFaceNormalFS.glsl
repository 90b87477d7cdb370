
  vec3 bpFaceNormalVC = cross(dFdx(vertexVC.xyz), dFdy(vertexVC.xyz));
  {
    float bpFL2 = dot(bpFaceNormalVC, bpFaceNormalVC);
    bpFaceNormalVC = bpFL2 > 0.0 ? bpFaceNormalVC * inversesqrt(bpFL2) : vec3(0.0, 0.0, 1.0);
    if (cameraParallel == 1 ? bpFaceNormalVC.z < 0.0 : dot(bpFaceNormalVC, vertexVC.xyz) > 0.0)
    {
      bpFaceNormalVC = -bpFaceNormalVC;
    }
  }
