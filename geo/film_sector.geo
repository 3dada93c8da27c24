// film_sector.geo -- the film domain of the 3-D models (issue 19, thesis
// Eqs 2.8-2.11): the disc sector 0 <= phi <= phi0 of radius R_out in the
// contact plane z = 0, the lens apex over the origin.  phi = 0 and phi =
// phi0 are mirror planes (no normal flux, Eq. 2.11: nothing to impose in a
// vertex-centred finite-volume scheme), P_f = 0 on the outer arc.  phi0 =
// 360 gives the whole disc (no mirror planes).
//
// Triangles (Frontal-Delaunay, so that the finite-volume transmissibilities,
// the cotangent weights (cot a + cot b) / 2 of each edge, are positive: the
// film tests check it), sized lc_fine within r_fine of the apex, growing
// linearly to lc_far at R_out, and (r_rim > 0) lc_rim in a band round
// the contact spot's rim.
//
// Physical groups (the C layer finds them by name): surface "Film"; curves
// "Mirror_0" (phi = 0), "Mirror_1" (phi = phi0), "Outer" (the arc).
//
// Alone its defaults mesh a 90 degree sector of fig2_9's film radius.
// Run:
//   gmsh geo/film_sector.geo -2 -format msh22 -o film_sector.msh

DefineConstant[
  R_out = {350e-6, Name "Input/Geometry/1Film radius [m]"},
  phi0 = {90, Choices{45, 90, 180, 360}, Name "Input/Geometry/2Sector angle [deg]"},
  r_fine = {100e-6, Name "Input/Mesh/1Fine region radius [m]"},
  lc_fine = {5e-6, Name "Input/Mesh/2Size within r_fine [m]"},
  lc_far = {30e-6, Name "Input/Mesh/3Size at R_out [m]"},
  r_rim = {0, Name "Input/Mesh/4Rim band centre [m] (0: none)"},
  w_rim = {20e-6, Name "Input/Mesh/5Rim band half-width [m]"},
  lc_rim = {2e-6, Name "Input/Mesh/6Size in the rim band [m]"}
];

narc = Ceil(phi0 / 90 - 1e-9);   // circle arcs span less than 180 degrees
Point(1) = {0, 0, 0, lc_fine};
full = (phi0 >= 360);
For k In {0 : narc - full}
  a = phi0 * Pi / 180 * k / narc;
  Point(2 + k) = {R_out * Cos(a), R_out * Sin(a), 0, lc_far};
EndFor
For k In {0 : narc - 1}
  Circle(10 + k) = {2 + k, 1, (full && k == narc - 1) ? 2 : 3 + k};
EndFor
If(!full)
  Line(1) = {1, 2};
  Line(2) = {2 + narc, 1};
  Curve Loop(1) = {1, 10 : 10 + narc - 1, 2};
  Plane Surface(1) = {1};
  Physical Curve("Mirror_0", 11) = {1};
  Physical Curve("Mirror_1", 12) = {2};
Else
  Curve Loop(1) = {10 : 10 + narc - 1};
  Plane Surface(1) = {1};
  Point{1} In Surface{1};
EndIf
Physical Surface("Film", 1) = {1};
Physical Curve("Outer", 13) = {10 : 10 + narc - 1};

Field[1] = Distance;
Field[1].PointsList = {1};
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = lc_fine;
Field[2].SizeMax = lc_far;
Field[2].DistMin = r_fine;
Field[2].DistMax = (R_out > 1.001 * r_fine) ? R_out : 1.001 * r_fine; // DistMax = DistMin makes the field degenerate (gmsh then meshes far coarser than lc_fine)
// the rim of the contact spot (where the EHL film pinches, a few um wide):
// lc_rim within w_rim of r = r_rim, growing by 10% of the distance beyond
If(r_rim > 0)
  Field[3] = MathEval;
  Field[3].F = Sprintf("%g + 0.1 * Max(0, Abs(Sqrt(x*x + y*y) - %g) - %g)", lc_rim, r_rim, w_rim);
  Field[4] = Min;
  Field[4].FieldsList = {2, 3};
  Background Field = 4;
Else
  Background Field = 2;
EndIf
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6; // Frontal-Delaunay: no obtuse boundary angles here (Delaunay, 5, left 4 negative weights at the apex corner of a 45 degree sector)
Mesh.MshFileVersion = 2.2; // getdp 3.2 here reads MSH 2.2 only (what ONELAB saves for it)
