// substrate_axi.pro -- the soft substrate of thesis Fig 2.14 in (r, z): an
// elastomer layer on a rigid support (geo/substrate_axi.geo), bound to the
// template lib/Elasticity_axi.pro.  The film load acts on the top z = 0.
//
// The load (operator hat loads or a load table; qn positive pushes into
// the solid, i.e. down here): lib/Surface_load_axi.pro.
//
// Run (csrc/elastic.c does this for a case with [substrate] model = elastic):
//   getdp pro/substrate_axi.pro -msh substrate.msh -solve Operator_axi \
//     -setnumber Y_sub 100e3 -setnumber nu_sub 0.49 -setnumber N_OpNodes 400 \
//     -setstring OpNodesFile opnodes.txt -setstring ResDir out/

DefineConstant[
  Y_sub  = {100e3, Name "Input/Material/1Substrate Young's modulus [Pa]"},
  nu_sub = {0.49,  Name "Input/Material/2Substrate Poisson's ratio [-]"}
];

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; SUR_SIDE = 14;

Include "lib/Surface_load_axi.pro";

Function {
  Y[]  = Y_sub;
  nu[] = nu_sub;
  n_out[] = Vector[0, 1, 0];   // out of the layer, into the film
}

Include "lib/Elasticity_axi.pro";
