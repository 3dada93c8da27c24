// electroadhesion.pro -- the lens above interdigitated electrodes of thesis
// section 5.4.6 (geo/electrode.geo) bound to lib/Electrostatics.pro.
//
// Electrodes: the stripes k odd are at +V0/2, k even at -V0/2, so that
// neighbours differ by V0 and V = 0 holds on the antisymmetry plane x = 0
// (the mirror stripe of k = 1 is at -V0/2).  With electrodes at +-V0
// instead every force of the linear models is 4x larger.
//
// Materials (Table 5.1 defaults; the C layer passes the case's values):
// ceramic, elastomer, effective pillar layer (phi eps_e + (1 - phi) eps_air,
// the same mixture for sigma: thesis 5.4.6), lens, air.  Model_Ele 2 uses
// the field-dependent air conductivity of Eq. 5.5,
//   sigma_air / sigma_0 = 1 + s_L E_0 log(1 + exp((|E| - E_c) / E_0)),
// written overflow-safe (softplus); every other conductivity is constant.
//
// Alone, its defaults solve the electrostatic model at V0 = 2 kV with P1 on
// the .geo's coarse default mesh and show V and E (PostOperation Ele_Views);
// energy.txt holds the field energy of the quarter domain and E_skin.txt
// the field round the lens, from which the C layer's eggshell integral takes
// the force (tests/test_formulations.c compares the energy with the C
// layer's run of the same problem).  The C layer passes the case's values
// (csrc/models/electro/electro_model.c).
// Run:
//   gmsh geo/electrode.geo -3 -format msh22 -o electrode.msh
//   getdp pro/electroadhesion.pro -msh electrode.msh -solve Electrostatics_V -pos Ele_Views

DefineConstant[
  V0 = {2000., Name "Input/Electrodes/0Applied voltage V0 [V]"},
  eps_c = {10., Name "Input/Materials/01Ceramic permittivity"},
  eps_e = {2.5, Name "Input/Materials/02Elastomer permittivity"},
  eps_L = {5., Name "Input/Materials/03Lens permittivity"},
  eps_air = {1., Name "Input/Materials/04Air permittivity"},
  phi = {0.2267, Name "Input/Materials/05Pillar filling ratio"},
  sig_c = {1e-13, Name "Input/Materials/11Ceramic conductivity [S/m]"},
  sig_e = {2.5e-14, Name "Input/Materials/12Elastomer conductivity [S/m]"},
  sig_L = {1e-12, Name "Input/Materials/13Lens conductivity [S/m]"},
  sig_air = {4e-15, Name "Input/Materials/14Air conductivity (zero field) [S/m]"},
  sig_s = {0., Name "Input/Materials/15Lens surface conductivity [S]"},
  E_c = {3e6, Name "Input/Materials/21Eq. 5.5 E_c [V/m]"},
  s_L = {1e-6, Name "Input/Materials/22Eq. 5.5 s_L [m/V]"},
  E_0 = {1e5, Name "Input/Materials/23Eq. 5.5 E_0 [V/m]"}
];
V_p = V0 / 2; V_n = V0 / 2;

Include "electroadhesion_data.pro";

Group {
  Ceramic = Region[ CERAMIC ]; Elastomer = Region[ ELASTOMER ]; Pillars = Region[ PILLARS ];
  Lens = Region[ LENS ]; Air = Region[ AIR ]; Lens_Sur = Region[ LENS_SUR ];
  Vol_Ele = Region[ {Ceramic, Elastomer, Pillars, Lens, Air} ];
  Sur_V0_Ele = Region[ ANTISYM ];
  Sur_Vp_Ele = Region[ EL_POS ];
  Sur_Vn_Ele = Region[ EL_NEG ];
  If(sig_s > 0)
    Sur_S_Ele = Region[ LENS_SUR ];
  EndIf
  Vol_Skin_Ele = ElementsOf[ Air, OnOneSideOf Lens_Sur ];
}

Function {
  epsr[ Ceramic ] = eps_c;
  epsr[ Elastomer ] = eps_e;
  epsr[ Pillars ] = phi * eps_e + (1 - phi) * eps_air;
  epsr[ Lens ] = eps_L;
  epsr[ Air ] = eps_air;
  sigma[ Ceramic ] = sig_c;
  sigma[ Elastomer ] = sig_e;
  sigma[ Pillars ] = phi * sig_e + (1 - phi) * sig_air;
  sigma[ Lens ] = sig_L;
  sigma[ Air ] = sig_air;
  sigma_s[] = sig_s;
  // Eq. 5.5, softplus(x) = max(x, 0) + log(1 + exp(-|x|))
  softplus[] = ($1 > 0 ? $1 : 0) + Log[ 1 + Exp[ -Fabs[$1] ] ];
  sigma_E[ Air ] = sig_air * (1 + s_L * E_0 * softplus[ (Norm[$1] - E_c) / E_0 ]);
  // its derivative over |E| for Newton: sigma_0 s_L sigmoid(x) / |E|
  sigmoid[] = ($1 > 0 ? 1 / (1 + Exp[ -$1 ]) : Exp[ $1 ] / (1 + Exp[ $1 ]));
  dsigma_E[ Air ] = sig_air * s_L * sigmoid[ (Norm[$1] - E_c) / E_0 ] / (Norm[$1] + 1e-3);
  dsigma_E[ Region[ {Ceramic, Elastomer, Pillars, Lens} ] ] = 0;
  sigma_E[ Ceramic ] = sig_c;
  sigma_E[ Elastomer ] = sig_e;
  sigma_E[ Pillars ] = phi * sig_e + (1 - phi) * sig_air;
  sigma_E[ Lens ] = sig_L;
}

Include "lib/Electrostatics.pro";
