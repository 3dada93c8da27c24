// hemisphere_axi.pro -- the elastic hemisphere of thesis section 2.2.7 in
// (r, z): binds the mesh tags of geo/hemisphere_axi.geo (from
// hemisphere_axi_data.pro, shared with the .geo) to the groups of the
// template lib/Elasticity.pro; the loading protocol (operator hat loads or
// a load table on the contact arc) is lib/Surface_load_axi.pro.
//
// Run (the C layer does this, see csrc/solid/elastic.c):
//   getdp pro/hemisphere_axi.pro -msh mesh.msh -solve Operator_axi \
//     -setnumber Y 1.365e6 -setnumber nu 0.49 -setnumber N_OpNodes 430 \
//     -setstring OpNodesFile opnodes.txt -setstring ResDir out/
//
// Outward normal: element normals point either way depending on orientation,
// so n_out is the element normal turned away from the sphere centre (0, 0).

Include "hemisphere_axi_data.pro";

DefineConstant[
  Y    = {1.365e6, Name "Input/Material/1Young's modulus [Pa]"},
  nu   = {0.49,    Name "Input/Material/2Poisson's ratio [-]"}
];

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];   // the film presses here
  Sur_Clamp_Mec = Region[ SUR_BASE ];   // the lens's base is clamped
  Sur_Fix_x_Mec = Region[ SUR_AXIS ];   // u_r = 0 on the axis
  Sur_Out_Mec   = Region[ SUR_FILM ];   // where the displacement is read
}

Y_Mec = Y; nu_Mec = nu;

Function {
  n_out[] = Normal[] * ((Normal[] * XYZ[] >= 0.) ? 1. : -1.);
}

Include "lib/Surface_load_axi.pro";
