// sphere_axi.geo -- a conducting sphere (radius a, gap s to the plane,
// centre at height a + s) above a grounded plane, in (r, z) for
// tests/test_electro.c.  Tags: 1 air, 11 plane z = 0 and the far arc
// (V = 0), 12 the sphere (V = V_p), 13 the axis (natural).  The far arc at
// R_out = 40 a.  Lengths in mm, mesh in m.
SetFactory("OpenCASCADE");
DefineConstant[ a = 1, s = 0.5, lc_gap = 0.01, lc_far = 4, R_out = 40 ];
d = a + s;
Disk(1) = {0, 0, 0, R_out};
Rectangle(2) = {0, 0, 0, R_out, R_out};
BooleanIntersection(3) = { Surface{1}; Delete; }{ Surface{2}; Delete; };
Disk(4) = {0, d, 0, a};
BooleanDifference(5) = { Surface{3}; Delete; }{ Surface{4}; Delete; };
e = 1e-6;
all() = Abs(Boundary{ Surface{5}; });
plane() = Curve In BoundingBox{-e, -e, -e, R_out + e, e, e};
axis() = Curve In BoundingBox{-e, -e, -e, e, R_out + e, e};
sph() = Curve In BoundingBox{-e, d - a - e, -e, a + e, d + a + e, e};
sph() -= axis();
far() = all();
far() -= plane();
far() -= axis();
far() -= sph();
Physical Surface(1) = {5};
Physical Curve(11) = {plane(), far()};
Physical Curve("Body", 12) = {sph()};
Physical Curve(13) = {axis()};
// fine in the gap, growing linearly away from it
Field[1] = MathEval;
Field[1].F = Sprintf("%g + 0.05 * Sqrt(x^2 + (y - %g)^2)", lc_gap, s / 2);
Field[2] = MathEval;
Field[2].F = Sprintf("%g", lc_far);
Field[3] = Min;
Field[3].FieldsList = {1, 2};
Background Field = 3;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.ScalingFactor = 1e-3;
