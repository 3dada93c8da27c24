// substrate_axi.pro -- the soft substrate of thesis Fig 2.14 in (r, z): an
// elastomer layer on a rigid support (geo/substrate_axi.geo; its tags from
// substrate_axi_data.pro, shared with the .geo) bound to the groups of the
// template lib/Elasticity.pro.  The film load acts on the top z = 0; the
// loading protocol (operator hat loads or a load table; qn positive pushes
// into the solid, i.e. down here) is lib/Surface_load_axi.pro.
//
// Run (csrc/solid/elastic.c does this for a case with [substrate] model = elastic):
//   getdp pro/substrate_axi.pro -msh substrate.msh -solve Operator_axi \
//     -setnumber Y_sub 100e3 -setnumber nu_sub 0.49 -setnumber N_OpNodes 400 \
//     -setstring OpNodesFile opnodes.txt -setstring ResDir out/

Include "substrate_axi_data.pro";

DefineConstant[
  Y_sub  = {100e3, Name "Input/Material/1Substrate Young's modulus [Pa]"},
  nu_sub = {0.49,  Name "Input/Material/2Substrate Poisson's ratio [-]"}
];

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];   // the film presses here
  Sur_Clamp_Mec = Region[ SUR_BASE ];   // on the rigid support
  Sur_Fix_x_Mec = Region[ SUR_AXIS ];   // u_r = 0 on the axis
  Sur_Out_Mec   = Region[ SUR_FILM ];   // where the displacement is read
}

Y_Mec = Y_sub; nu_Mec = nu_sub;

Function {
  n_out[] = Vector[0, 1, 0];   // out of the layer, into the film
}

Include "lib/Surface_load_axi.pro";
