// hemisphere_axi.geo -- (r, z) half-section of the elastic hemisphere of
// thesis section 2.2.3/2.2.7: radius R_L, base plane z = 0 (fixed), apex at
// z = -R_L touching the film.  The arc is the contact surface (film side).
//
// Mesh grading (Distance + Threshold fields, all sizes named):
//   lc_fine   element size on the arc for r < r_fine            [m]
//   growth    size increase per unit distance away from there   [-]
//   lc_far    largest element size                              [m]
//
// Alone its defaults are make hertz's mesh (R_L from the _data file); the C
// layer sets every value from the case file with -setnumber.
// Run:
//   gmsh geo/hemisphere_axi.geo -2 -format msh22 -o hemisphere_axi.msh
// Physical groups: tags and R_L from pro/hemisphere_axi_data.pro (shared
// with pro/hemisphere_axi.pro); the names below are what the C layer reads.

Include "../pro/hemisphere_axi_data.pro";

DefineConstant[
  r_fine  = {4.0e-4, Name "Input/Mesh/1Fine region radius [m]"},
  lc_fine = {1.0e-6, Name "Input/Mesh/2Fine size on the arc [m]"},
  growth  = {0.15,   Name "Input/Mesh/3Growth rate [-]"},
  lc_far  = {1.5e-4, Name "Input/Mesh/4Far size [m]"}
];

Point(1) = {0, 0, 0, lc_far};       // centre of the base
Point(2) = {R_L, 0, 0, lc_far};     // equator
Point(3) = {0, -R_L, 0, lc_fine};   // apex
Line(1)   = {1, 2};                 // base z = 0
Circle(2) = {2, 1, 3};              // contact surface (arc)
Line(3)   = {3, 1};                 // symmetry axis r = 0
Curve Loop(1) = {1, 2, 3};
Plane Surface(1) = {1};

// Fine near the arc (depth) ...
Field[1] = Distance;
Field[1].CurvesList = {2};
Field[1].NumPointsPerCurve = Ceil(1.6 * R_L / lc_fine);
Field[2] = Threshold;
Field[2].InField = 1;
Field[2].SizeMin = lc_fine;
Field[2].SizeMax = lc_far;
Field[2].DistMin = 0;
Field[2].DistMax = (lc_far - lc_fine) / growth;
// ... and near the apex (r < r_fine along the arc).
Field[3] = Distance;
Field[3].PointsList = {3};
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
Physical Curve("Sur_Film", SUR_FILM) = {2};
Physical Curve("Sur_Base", SUR_BASE) = {1};
Physical Curve("Sur_Axis", SUR_AXIS) = {3};
Physical Point("Pnt_Apex", PNT_APEX) = {3};
Mesh.MshFileVersion = 2.2; // getdp 3.2 here reads MSH 2.2 only (what ONELAB saves for it)
