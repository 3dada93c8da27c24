// substrate_axi.geo -- (r, z) section of a soft substrate (thesis 2.5.1,
// appendix, Fig 2.14): an elastomer layer of thickness H_sub and radius
// R_sub on a rigid support.  The top z = 0 carries the film; the bottom
// z = -H_sub sits on the support (clamped, it moves as Eq. 2.29 with the
// support, a rigid offset the C layer puts into the gap); the side
// r = R_sub is free.
//
// Mesh grading as geo/hemisphere_axi.geo (same keys of [mesh]):
//   lc_fine   element size on the top for r < r_fine            [m]
//   growth    size increase per unit distance away from there   [-]
//   lc_far    largest element size                              [m]
//
// The C layer sets every value from the case file with -setnumber.
// Run:
//   gmsh geo/substrate_axi.geo -2 -format msh22 -o substrate_axi.msh
// Physical groups: tags from pro/substrate_axi_data.pro (shared with
// pro/substrate_axi.pro); the names below are what the C layer reads.

Include "../pro/substrate_axi_data.pro";

DefineConstant[
  H_sub   = {250e-6, Name "Input/Geometry/2Substrate layer thickness [m]"},
  R_sub   = {4e-3,   Name "Input/Geometry/3Substrate radius [m]"},
  r_fine  = {4.0e-4, Name "Input/Mesh/1Fine region radius [m]"},
  lc_fine = {1.0e-6, Name "Input/Mesh/2Fine size on the top [m]"},
  growth  = {0.15,   Name "Input/Mesh/3Growth rate [-]"},
  lc_far  = {1.5e-4, Name "Input/Mesh/4Far size [m]"}
];

lc_b = Min[lc_far, H_sub / 4];
Point(1) = {0, 0, 0, lc_fine};       // top, on the axis (under the apex)
Point(2) = {R_sub, 0, 0, lc_far};
Point(3) = {R_sub, -H_sub, 0, lc_far};
Point(4) = {0, -H_sub, 0, lc_b};
Line(1) = {1, 2};                    // top: the film side
Line(2) = {2, 3};                    // side, free
Line(3) = {3, 4};                    // bottom, on the support
Line(4) = {4, 1};                    // axis
Curve Loop(1) = {1, 2, 3, 4};
Plane Surface(1) = {1};

// fine near the top surface for r < r_fine, graded with depth and radius
Field[1] = Distance;
Field[1].CurvesList = {1};
Field[1].NumPointsPerCurve = Ceil(1.2 * R_sub / lc_fine);
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = lc_fine;
Field[2].SizeMax = lc_far;
Field[2].DistMin = 0;
Field[2].DistMax = (lc_far - lc_fine) / growth;
Field[3] = Distance;
Field[3].PointsList = {1};
Field[4] = Threshold;
Field[4].InField = 3;
Field[4].SizeMin = lc_fine;
Field[4].SizeMax = lc_far;
Field[4].DistMin = r_fine;
Field[4].DistMax = r_fine + (lc_far - lc_fine) / growth;
Field[5] = Max;
Field[5].FieldsList = {2, 4};
Background Field = 5;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm = 6;

Physical Surface("Vol_Mec", VOL_MEC) = {1};
Physical Curve("Sur_Film", SUR_FILM) = {1};
Physical Curve("Sur_Base", SUR_BASE) = {3};
Physical Curve("Sur_Axis", SUR_AXIS) = {4};
Physical Curve("Sur_Side", SUR_SIDE) = {2};
Mesh.MshFileVersion = 2.2; // getdp 3.2 here reads MSH 2.2 only (what ONELAB saves for it)
