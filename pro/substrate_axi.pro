// substrate_axi.pro -- the soft substrate of thesis Fig 2.14 in (r, z): an
// elastomer layer on a rigid support (geo/substrate_axi.geo), bound to the
// template lib/Elasticity_axi.pro.  The film load acts on the top z = 0.
//
// Loads (qn: normal pressure [Pa], positive pushes into the solid, i.e.
// down here):
//   Load_Mode = 0  unit hat load of operator node $OpNode (resolution Operator_axi)
//   Load_Mode = 1  table (r, q) from LoadFile (resolution Elasticity_axi)
//
// Run (csrc/elastic.c does this for a case with [substrate] model = elastic):
//   getdp pro/substrate_axi.pro -msh substrate.msh -solve Operator_axi \
//     -setnumber Y_sub 100e3 -setnumber nu_sub 0.49 -setnumber N_OpNodes 400 \
//     -setstring OpNodesFile opnodes.txt -setstring ResDir out/

DefineConstant[
  Y_sub  = {100e3, Name "Input/Material/1Substrate Young's modulus [Pa]"},
  nu_sub = {0.49,  Name "Input/Material/2Substrate Poisson's ratio [-]"},
  Load_Mode = {0, Choices{0 = "operator hat loads", 1 = "load table"}, Name "Input/Load/1Mode"},
  LoadFile = {"load.txt", Name "Input/Load/2Load table (r q)", Visible 0}
];

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; SUR_SIDE = 14;

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];
  Sur_Clamp_Mec = Region[ SUR_BASE ];
  Sur_Fix_r_Mec = Region[ SUR_AXIS ];
  Sur_Fix_z_Mec = Region[ {} ];
  Sur_Out_Mec   = Region[ SUR_FILM ];
}

If(Load_Mode == 0)
  Include "lib/Operator_nodes.pro";
EndIf

Function {
  Y[]  = Y_sub;
  nu[] = nu_sub;
  n_out[] = Vector[0, 1, 0];   // out of the layer, into the film
  If(Load_Mode == 1)
    load_tbl() = ListFromFile[ LoadFile ];
    qn[] = InterpolationLinear[ X[] ]{ load_tbl() };
  Else
    qn[] = OpHat[];
  EndIf
}

Include "lib/Elasticity_axi.pro";
