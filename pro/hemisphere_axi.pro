// hemisphere_axi.pro -- the elastic hemisphere of thesis section 2.2.7 in
// (r, z): binds the mesh tags of geo/hemisphere_axi.geo to the template
// lib/Elasticity_axi.pro and defines the load on the contact arc.
//
// The load (operator hat loads or a load table): lib/Surface_load_axi.pro.
//
// Run (the C layer does this, see csrc/elastic.c):
//   getdp pro/hemisphere_axi.pro -msh mesh.msh -solve Operator_axi \
//     -setnumber Y 1.365e6 -setnumber nu 0.49 -setnumber N_OpNodes 430 \
//     -setstring OpNodesFile opnodes.txt -setstring ResDir out/
//
// Outward normal: element normals point either way depending on orientation,
// so n_out is the element normal turned away from the sphere centre (0, 0).

DefineConstant[
  Y    = {1.365e6, Name "Input/Material/1Young's modulus [Pa]"},
  nu   = {0.49,    Name "Input/Material/2Poisson's ratio [-]"},
  R_L  = {1.7e-3,  Name "Input/Geometry/1Lens radius [m]"}
];

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; PNT_APEX = 21;

Include "lib/Surface_load_axi.pro";

Function {
  Y_mat = Y; nu_mat = nu;
  Y[]  = Y_mat;
  nu[] = nu_mat;
  n_out[] = Normal[] * ((Normal[] * XYZ[] >= 0.) ? 1. : -1.);
}

Include "lib/Elasticity_axi.pro";
