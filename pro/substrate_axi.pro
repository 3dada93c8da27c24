// substrate_axi.pro -- the soft substrate of thesis Fig 2.14 in (r, z): an
// elastomer layer on a rigid support (geo/substrate_axi.geo; its tags from
// substrate_axi_data.pro, shared with the .geo) bound to the groups of the
// template lib/Elasticity.pro.  The film load acts on the top z = 0; the
// loading protocol (qn positive pushes into the solid, i.e. down here) is
// lib/Surface_load_axi.pro.
//
// Alone (Load_Mode = 2, the default), the layer carries the Hertz pressure
// of fig2_9's lens (contact radius a_H = 250 um, P0 = 2 a_H E*_L / (pi R_H),
// E*_L = Y_L / (1 - nu_L^2) of the lens: R_H = 1.7 mm, Y_L = 1.365 MPa,
// nu_L = 0.49), written here, and shows u and the pressure as views;
// u_centre.txt holds the displacement at r = 0 (tests/test_formulations.c
// compares it with the C layer's substrate operator under the same load).
// The C layer selects Load_Mode 0 (operator hat loads) or 1 (a load table)
// and passes the case's values (csrc/solid/elastic.c).
//
// Run:
//   gmsh geo/substrate_axi.geo -2 -format msh22 -o substrate_axi.msh
//   getdp pro/substrate_axi.pro -msh substrate_axi.msh -solve Elasticity_axi -pos Fields_axi

Include "substrate_axi_data.pro";

DefineConstant[
  Y_sub  = {100e3, Name "Input/Material/1Substrate Young's modulus [Pa]"},
  nu_sub = {0.49,  Name "Input/Material/2Substrate Poisson's ratio [-]"},
  Load_Mode = {2, Choices{0 = "operator hat loads", 1 = "load table", 2 = "Hertz pressure"},
               Name "Input/Load/1Mode"},
  a_H  = {250e-6,  Name "Input/Load/3Hertz contact radius [m]", Visible Load_Mode == 2},
  R_H  = {1.7e-3,  Name "Input/Load/4Lens radius of the Hertz load [m]", Visible Load_Mode == 2},
  Y_L  = {1.365e6, Name "Input/Load/5Lens Young's modulus [Pa]", Visible Load_Mode == 2},
  nu_L = {0.49,    Name "Input/Load/6Lens Poisson's ratio [-]", Visible Load_Mode == 2}
];

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];   // the film presses here
  Sur_Clamp_Mec = Region[ SUR_BASE ];   // on the rigid support
  Sur_Fix_x_Mec = Region[ SUR_AXIS ];   // u_r = 0 on the axis
  Sur_Out_Mec   = Region[ SUR_FILM ];   // where the displacement is read
}

Y_Mec = Y_sub; nu_Mec = nu_sub;
X_Centre = 0; Y_Centre = 0;   // the load's centre on the top

Function {
  n_out[] = Vector[0, 1, 0];   // out of the layer, into the film
  P0_H = 2 * a_H * Y_L / (1 - nu_L^2) / (Pi * R_H);
  If(Load_Mode == 2)
    qn[] = P0_H * Sqrt[ Max[ 0., 1 - (X[] / a_H)^2 ] ];
  EndIf
}

Include "lib/Surface_load_axi.pro";
