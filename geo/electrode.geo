// electrode.geo -- the quarter domain of thesis section 5.4.6 / Fig 5.4:
// a glass lens at gap delta above a micropatterned elastomer on
// interdigitated stripe electrodes on a ceramic substrate.
//
// Coordinates: x across the stripes, y along them, z up; z = 0 is the
// electrode plane (ceramic top).  Ceramic z in [-h_c, 0], elastomer
// [0, h_e], effective pillar layer [h_e, h_e + h_p], lens apex at
// z0 = h_e + h_p + delta on the axis x = y = 0.  The domain is the quarter
// x in [0, x_m], y in [0, y_m], z in [-h_c, z_m - h_c]; x = 0 is the
// antisymmetry plane (V = 0), y = 0 the symmetry plane.
// Electrodes: n_q = n/2 zero-thickness stripes of width 2a, centred at
// x = (2k - 1) b (k = 1..n_q), from y = 0 to y = w_a/2 = b (n - 1) + a.
//
// Lengths in um (OpenCASCADE), the mesh is written in m.  Every dimension
// is a DefineConstant, set from the case file with -setnumber.
// Run:
//   gmsh geo/electrode.geo -3 -format msh22 -o electrode.msh
//
// Physical groups: tags from pro/electroadhesion_data.pro (shared with
// pro/electroadhesion.pro), named here (the C layer finds them by name):
//   volumes   ceramic, elastomer, pillar layer, lens, air
//   surfaces  electrodes k odd (V = +V0/2), electrodes k even
//             (V = -V0/2), the antisymmetry plane x = 0 (V = 0),
//             "Lens_Sur" the lens surface (its boundary towards the air and
//             the antisymmetry/symmetry planes excluded: the body for the force)
SetFactory("OpenCASCADE");
Include "../pro/electroadhesion_data.pro";

// inputs in SI units (the case file's values), converted to um below.
// Alone, the mesh is coarse at the electrode edges and the lens apex (15 and
// 12 um: tests/electro_routes.case's, ~1 min of gmsh; the lens force is then
// a few % off); the case files set finer sizes (cases/table5_1.case).
DefineConstant[
  x_m = {0.02, Name "Input/Geometry/01Domain x extent [m]"},
  y_m = {0.02, Name "Input/Geometry/02Domain y extent [m]"},
  z_m = {0.04, Name "Input/Geometry/03Domain height [m]"},
  h_c = {3e-3, Name "Input/Geometry/04Ceramic thickness [m]"},
  h_e = {55e-6, Name "Input/Geometry/05Elastomer thickness [m]"},
  h_p = {7e-6, Name "Input/Geometry/06Pillar layer height [m]"},
  delta = {1e-6, Name "Input/Geometry/07Gap lens - pillar tops [m]"},
  n_el = {16, Name "Input/Geometry/08Electrodes (stripes, even)"},
  a_el = {110e-6, Name "Input/Geometry/09Electrode half-width [m]"},
  b_el = {190e-6, Name "Input/Geometry/10Electrode half-pitch [m]"},
  R_L = {0.0155, Name "Input/Geometry/11Lens radius [m]"},
  a_L = {8e-3, Name "Input/Geometry/12Lens aperture radius [m]"},
  h_L = {4e-3, Name "Input/Geometry/13Lens height [m]"},
  lc_edge = {15e-6, Name "Input/Mesh/1Size at the electrode edges [m]"},
  lc_gap = {12e-6, Name "Input/Mesh/2Size on the lens at its apex [m]"},
  lc_far = {2.5e-3, Name "Input/Mesh/3Far-field size [m]"},
  grow = {0.3, Name "Input/Mesh/4Growth per unit distance [-]"},
  n_sample = {400, Name "Input/Mesh/5Edge samples of the distance field", Visible 0}
];
um = 1e6;
Lx = x_m * um; Ly = y_m * um; Lz = z_m * um;
Hc = h_c * um; He = h_e * um; Hp = h_p * um; Dg = delta * um;
Ael = a_el * um; Bel = b_el * um;
RL = R_L * um; AL = a_L * um; HL = h_L * um;
LCe = lc_edge * um; LCg = lc_gap * um; LCf = lc_far * um;

n_q = n_el / 2;
w_half = Bel * (n_el - 1) + Ael;
z_p = He + Hp;
z0 = z_p + Dg;
e = 1e-3; // above OCC's bounding-box padding (~1e-7 model units)

Box(1) = {0, 0, -Hc, Lx, Ly, Hc};
Box(2) = {0, 0, 0, Lx, Ly, He};
Box(3) = {0, 0, He, Lx, Ly, Hp};
Box(4) = {0, 0, z_p, Lx, Ly, Lz - Hc - z_p};
Sphere(5) = {0, 0, z0 + RL, RL};
Rotate {{1, 0, 0}, {0, 0, z0 + RL}, Pi / 2} { Volume{5}; } // its poles away from the apex
Cylinder(6) = {0, 0, z0, 0, 0, HL, AL};
BooleanIntersection(7) = { Volume{5}; Delete; }{ Volume{6}; Delete; };
Box(8) = {0, 0, z0 - 1, AL + 10, AL + 10, HL + 10};
BooleanIntersection(9) = { Volume{7}; Delete; }{ Volume{8}; Delete; }; // the quarter lens
For k In {1 : n_q}
  Rectangle(100 + k) = {(2 * k - 1) * Bel - Ael, 0, 0, 2 * Ael, w_half};
EndFor
BooleanFragments{ Volume{1, 2, 3, 4, 9}; Delete; }{ Surface{101 : 100 + n_q}; Delete; }

// classify
cer() = Volume In BoundingBox{-e, -e, -Hc - e, Lx + e, Ly + e, e};
ela() = Volume In BoundingBox{-e, -e, -e, Lx + e, Ly + e, He + e};
pil() = Volume In BoundingBox{-e, -e, He - e, Lx + e, Ly + e, z_p + e};
lens() = Volume In BoundingBox{-1000, -1000, z0 - 1000, AL + 1000, AL + 1000, z0 + HL + 1000}; // OCC pads a sphere's box loosely
air() = Volume In BoundingBox{-e, -e, z_p - e, Lx + e, Ly + e, Lz - Hc + e};
air() -= lens();
Physical Volume("Ceramic", CERAMIC) = {cer()};
Physical Volume("Elastomer", ELASTOMER) = {ela()};
Physical Volume("Pillars", PILLARS) = {pil()};
Physical Volume("Lens", LENS) = {lens()};
Physical Volume("Air", AIR) = {air()};

pos() = {}; neg() = {};
For k In {1 : n_q}
  xc = (2 * k - 1) * Bel;
  s() = Surface In BoundingBox{xc - Ael - e, -e, -e, xc + Ael + e, w_half + e, e};
  If(k % 2 == 1)
    pos() += s();
  Else
    neg() += s();
  EndIf
EndFor
Physical Surface("El_Pos", EL_POS) = {pos()};
Physical Surface("El_Neg", EL_NEG) = {neg()};
Physical Surface("Antisym", ANTISYM) = Surface In BoundingBox{-e, -e, -Hc - e, e, Ly + e, Lz - Hc + e};
lsur() = Abs(Boundary{ Volume{lens()}; });
lx0() = Surface In BoundingBox{-e, -e, -e, e, Ly + e, Lz};
ly0() = Surface In BoundingBox{-e, -e, -e, Lx + e, e, Lz};
lsur() -= lx0();
lsur() -= ly0();
Physical Surface("Lens_Sur", LENS_SUR) = {lsur()};

// sizes: electrode edges, electrodes, the lens near its apex, far field
el_curves() = Abs(Boundary{ Surface{pos(), neg()}; });
Field[1] = Distance;
Field[1].CurvesList = {el_curves()};
Field[1].NumPointsPerCurve = n_sample;
Field[2] = MathEval;
Field[2].F = Sprintf("%g + %g * F1", LCe, grow);
Field[3] = Distance;
Field[3].FacesList = {lsur()};
Field[3].NumPointsPerCurve = 100;
// along the lens the gap opens as r^2 / 2 RL: the size follows the gap
Field[4] = MathEval;
Field[4].F = Sprintf("%g + 0.5 * (x^2 + y^2) / %g + %g * F3", LCg, RL, grow);
Field[5] = MathEval;
Field[5].F = Sprintf("%g", LCf);
Field[6] = Min;
Field[6].FieldsList = {2, 4, 5};
Background Field = 6;
Mesh.MeshSizeExtendFromBoundary = 0;
Mesh.MeshSizeFromPoints = 0;
Mesh.MeshSizeFromCurvature = 0;
Mesh.Algorithm3D = 10; // HXT
Mesh.ScalingFactor = 1e-6;
Mesh.MshFileVersion = 2.2; // getdp 3.2 here reads MSH 2.2 only (what ONELAB saves for it)
