// sphere_field_axi.geo -- a sphere (radius a, centre at the origin) in a
// uniform field between two plane electrodes at z = -L (V = 0) and z = +L
// (V = V_p), in (r, z), for the surface-conductivity test of
// tests/test_electro.c.  The side r = L is insulating (natural), as is the
// axis.  Tags: 1 outer medium, 2 sphere, 11 bottom electrode, 12 top
// electrode, 14 the sphere's surface (surface conductivity), 13 axis.
// Lengths in mm, mesh in m.
SetFactory("OpenCASCADE");
DefineConstant[ a = 1, L = 20, lc_s = 0.02, lc_far = 2 ];
Rectangle(1) = {0, -L, 0, L, 2 * L};
Disk(2) = {0, 0, 0, a};
Rectangle(3) = {0, -a, 0, a, 2 * a};
BooleanIntersection(4) = { Surface{2}; Delete; }{ Surface{3}; Delete; };
BooleanFragments{ Surface{1}; Delete; }{ Surface{4}; Delete; }
e = 1e-6;
sph_s() = Surface In BoundingBox{-e, -a - e, -e, a + e, a + e, e};
out_s() = Surface{:};
out_s() -= sph_s();
bot() = Curve In BoundingBox{-e, -L - e, -e, L + e, -L + e, e};
top() = Curve In BoundingBox{-e, L - e, -e, L + e, L + e, e};
axis() = Curve In BoundingBox{-e, -L - e, -e, e, L + e, e};
arc() = Curve In BoundingBox{-e, -a - e, -e, a + e, a + e, e};
arc() -= axis();
Physical Surface(1) = {out_s()};
Physical Surface(2) = {sph_s()};
Physical Curve(11) = {bot()};
Physical Curve("Body", 12) = {top()};
Physical Curve(13) = {axis()};
Physical Curve(14) = {arc()};
// fine on the sphere, growing linearly away from it
Field[1] = MathEval;
Field[1].F = Sprintf("%g + 0.1 * Abs(Sqrt(x^2 + y^2) - %g)", lc_s, a);
Field[2] = MathEval;
Field[2].F = Sprintf("%g", lc_far);
Field[3] = Min;
Field[3].FieldsList = {1, 2};
Background Field = 3;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.ScalingFactor = 1e-3;
