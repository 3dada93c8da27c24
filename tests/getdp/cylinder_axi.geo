// cylinder_axi.geo -- patch-test geometry: the (r, z) section of a hollow
// cylinder r_i < r < r_o, 0 < z < L, unstructured triangles.
// gmsh tests/getdp/cylinder_axi.geo -2 -format msh22 -o cyl.msh
DefineConstant[
  r_i = {0.5e-3, Name "Input/Geometry/1Inner radius [m]"},
  r_o = {1.5e-3, Name "Input/Geometry/2Outer radius [m]"},
  L   = {2.0e-3, Name "Input/Geometry/3Height [m]"},
  lc  = {0.2e-3, Name "Input/Mesh/1Element size [m]"}
];
VOL = 1; BOTTOM = 12; TOP = 11; SIDES = 13;
Point(1) = {r_i, 0, 0, lc}; Point(2) = {r_o, 0, 0, lc};
Point(3) = {r_o, L, 0, lc}; Point(4) = {r_i, L, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Physical Surface("Vol_Mec", VOL) = {1};
Physical Curve("Top", TOP) = {3};
Physical Curve("Bottom", BOTTOM) = {1};
Physical Curve("Sides", SIDES) = {2, 4};
