// plate.geo -- parallel-plate capacitor for tests/test_electro.c: a
// dielectric slab L x L x d between the electrode planes z = 0 (V = 0,
// tag 11) and z = d (V = V_p, tag 12); the side walls are natural
// (n . D = 0), so the exact field is uniform.  Lengths in um, mesh in m.
SetFactory("OpenCASCADE");
DefineConstant[ L = 1000, d = 100, lc = 50 ];
Box(1) = {0, 0, 0, L, L, d};
Mesh.CharacteristicLengthMax = lc;
Mesh.ScalingFactor = 1e-6;
eps = 1e-3; // above OCC's bounding-box padding
Physical Volume(1) = {1};
Physical Surface(11) = Surface In BoundingBox{-eps, -eps, -eps, L + eps, L + eps, eps};
Physical Surface("Body", 12) = Surface In BoundingBox{-eps, -eps, d - eps, L + eps, L + eps, d + eps};
