// hemisphere_axi.pro -- the elastic hemisphere of thesis section 2.2.7 in
// (r, z): binds the mesh tags of geo/hemisphere_axi.geo (from
// hemisphere_axi_data.pro, shared with the .geo) to the groups of the
// template lib/Elasticity.pro; the loading protocol is
// lib/Surface_load_axi.pro.
//
// Alone (Load_Mode = 2, the default), it solves the hemisphere under the
// Hertz pressure of contact radius a_H (250 um, make hertz's), written here:
// q(r) = P0 sqrt(1 - r^2/a_H^2), P0 = 2 a_H E* / (pi R_L), E* = Y / (1 - nu^2),
// and shows u, |u| and the pressure as views; u_apex.txt holds the apex
// displacement (tests/test_formulations.c compares it with make hertz's
// u_z_apex_m).  The C layer selects Load_Mode 0 (operator hat loads) or 1
// (a load table) and passes the case's values (csrc/solid/elastic.c).
//
// Run:
//   gmsh geo/hemisphere_axi.geo -2 -format msh22 -o hemisphere_axi.msh
//   getdp pro/hemisphere_axi.pro -msh hemisphere_axi.msh -solve Elasticity_axi -pos Fields_axi
//
// Outward normal: element normals point either way depending on orientation,
// so n_out is the element normal turned away from the sphere centre (0, 0).

Include "hemisphere_axi_data.pro";

DefineConstant[
  Y    = {1.365e6, Name "Input/Material/1Young's modulus [Pa]"},
  nu   = {0.49,    Name "Input/Material/2Poisson's ratio [-]"},
  Load_Mode = {2, Choices{0 = "operator hat loads", 1 = "load table", 2 = "Hertz pressure"},
               Name "Input/Load/1Mode"},
  a_H  = {250e-6,  Name "Input/Load/3Hertz contact radius [m]", Visible Load_Mode == 2}
];

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];   // the film presses here
  Sur_Clamp_Mec = Region[ SUR_BASE ];   // the lens's base is clamped
  Sur_Fix_x_Mec = Region[ SUR_AXIS ];   // u_r = 0 on the axis
  Sur_Out_Mec   = Region[ SUR_FILM ];   // where the displacement is read
}

Y_Mec = Y; nu_Mec = nu;
X_Centre = 0; Y_Centre = -R_L;   // the apex

Function {
  n_out[] = Normal[] * ((Normal[] * XYZ[] >= 0.) ? 1. : -1.);
  E_star = Y / (1 - nu^2);
  P0_H = 2 * a_H * E_star / (Pi * R_L);
  If(Load_Mode == 2)
    qn[] = P0_H * Sqrt[ Max[ 0., 1 - (X[] / a_H)^2 ] ];
  EndIf
}

Include "lib/Surface_load_axi.pro";
