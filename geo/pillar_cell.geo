// pillar_cell.geo -- one eighth of the square unit cell of a rigid
// micropillar array pressed into a soft elastic layer (thesis section 4.3.2,
// Fig 4.3(c)): the triangle between the pillar centre O = (0, 0), the axis
// midpoint alpha = (d_p/2, 0) and the diagonal midpoint beta = (d_p/2,
// d_p/2), over the layer z in [-H, 0] on a rigid support at z = -H.  The
// pillar top is the sector r < r_p of the surface z = 0.
//
// Lengths in um (OpenCASCADE), the mesh is written in m.  Every dimension
// is a DefineConstant, set from the case file with -setnumber.
//
// Physical groups: tags from pro/pillar_cell_data.pro (shared with
// pro/pillar_cell.pro), named here ("Foot", "Free", ...: the C layer finds
// them by name): the elastomer, the pillar-top footprint (z = 0, r < r_p),
// the free surface (z = 0, r > r_p), the support z = -H, the mirror planes
// y = 0, x = d_p/2 and y = x (diagonal).
// Mesh: lc_edge at the footprint's edge r = r_p, growing by `grow` per unit
// distance from it, at most lc_surf on the surface z = 0 and lc_far below.
// Run:
//   gmsh geo/pillar_cell.geo -3 -format msh22 -o pillar_cell.msh
SetFactory("OpenCASCADE");
Include "../pro/pillar_cell_data.pro";

DefineConstant[
  d_p = {14e-6, Name "Input/Geometry/1Pillar period d_p [m]"},
  r_p = {3.5e-6, Name "Input/Geometry/2Pillar radius r_p [m]"},
  H = {140e-6, Name "Input/Geometry/3Layer thickness H [m]"},
  lc_edge = {0.1e-6, Name "Input/Mesh/1Size at the pillar edge [m]"},
  lc_surf = {0.5e-6, Name "Input/Mesh/2Largest size on the surface [m]"},
  lc_far = {20e-6, Name "Input/Mesh/3Largest size [m]"},
  grow = {0.3, Name "Input/Mesh/4Growth per unit distance [-]"},
  n_sample = {200, Name "Input/Mesh/5Edge samples of the distance field", Visible 0}
];
um = 1e6;
D = d_p * um; Rp = r_p * um; Hh = H * um;
LCe = lc_edge * um; LCs = lc_surf * um; LCf = lc_far * um;
e = 1e-4 * Rp;

// the top face: triangle O alpha beta, split by the footprint arc
Point(1) = {0, 0, 0};
Point(2) = {D / 2, 0, 0};
Point(3) = {D / 2, D / 2, 0};
Point(4) = {Rp, 0, 0};
Point(5) = {Rp / Sqrt(2), Rp / Sqrt(2), 0};
Line(1) = {1, 4};
Line(2) = {4, 2};
Line(3) = {2, 3};
Line(4) = {3, 5};
Line(5) = {5, 1};
Circle(6) = {4, 1, 5};
Curve Loop(1) = {1, 6, 5};
Plane Surface(1) = {1};
Curve Loop(2) = {2, 3, 4, -6};
Plane Surface(2) = {2};
out[] = Extrude {0, 0, -Hh} { Surface{1, 2}; };
Coherence;

foot() = Surface In BoundingBox{-e, -e, -e, Rp + e, Rp + e, e};
top() = Surface In BoundingBox{-e, -e, -e, D / 2 + e, D / 2 + e, e};
top() -= foot();
bot() = Surface In BoundingBox{-e, -e, -Hh - e, D / 2 + e, D / 2 + e, -Hh + e};
ymir() = Surface In BoundingBox{-e, -e, -Hh - e, D / 2 + e, e, e};
xmir() = Surface In BoundingBox{D / 2 - e, -e, -Hh - e, D / 2 + e, D / 2 + e, e};
all() = Surface{:};
diag() = all();
diag() -= foot(); diag() -= top(); diag() -= bot(); diag() -= ymir(); diag() -= xmir();
// interior faces (the cylinder under the footprint) are not boundaries
vols() = Volume{:};
bnd() = Abs(Boundary{ Volume{vols()}; });
diag2() = {};
For i In {0 : #diag() - 1}
  isb = 0;
  For j In {0 : #bnd() - 1}
    If(bnd(j) == diag(i))
      isb++;
    EndIf
  EndFor
  If(isb == 1)
    diag2() += diag(i);
  EndIf
EndFor

Physical Volume("Elastomer", ELASTOMER) = {vols()};
Physical Surface("Foot", FOOT) = {foot()};
Physical Surface("Free", FREE) = {top()};
Physical Surface("Support", SUPPORT) = {bot()};
Physical Surface("Mirror_y0", YMIR) = {ymir()};
Physical Surface("Mirror_x", XMIR) = {xmir()};
Physical Surface("Mirror_diag", DIAG) = {diag2()};

// sizes: fine at the footprint edge, graded away from it
Field[1] = Distance;
Field[1].CurvesList = {6};
Field[1].NumPointsPerCurve = n_sample;
Field[2] = MathEval;
Field[2].F = Sprintf("Min(%g + %g * F1, %g + %g * Abs(z))", LCe, grow, LCs, grow);
Field[3] = MathEval;
Field[3].F = Sprintf("%g", LCf);
Field[4] = Min;
Field[4].FieldsList = {2, 3};
Background Field = 4;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 10;
Mesh.ScalingFactor = 1e-6;
Mesh.MshFileVersion = 2.2; // getdp 3.2 here reads MSH 2.2 only (what ONELAB saves for it)
