// hemisphere_axi.pro -- the elastic hemisphere of thesis section 2.2.7 in
// (r, z): binds the mesh tags of geo/hemisphere_axi.geo to the template
// lib/Elasticity_axi.pro and defines the load on the contact arc.
//
// Loads (qn: normal pressure [Pa], positive pushes into the solid):
//   Load_Mode = 0  unit hat load of operator node $OpNode (resolution Operator_axi)
//   Load_Mode = 1  table (r, q) read from LoadFile ("count, then r q pairs"),
//                  linearly interpolated in r (resolution Elasticity_axi)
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
  R_L  = {1.7e-3,  Name "Input/Geometry/1Lens radius [m]"},
  Load_Mode = {0, Choices{0 = "operator hat loads", 1 = "load table"}, Name "Input/Load/1Mode"},
  LoadFile = {"load.txt", Name "Input/Load/2Load table (r q)", Visible 0}
];

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; PNT_APEX = 21;

Group {
  Vol_Mec      = Region[ VOL_MEC ];
  Sur_Load_Mec = Region[ SUR_FILM ];
  Sur_Clamp_Mec = Region[ SUR_BASE ];
  Sur_Fix_r_Mec = Region[ SUR_AXIS ];
  Sur_Fix_z_Mec = Region[ {} ];
  Sur_Out_Mec  = Region[ SUR_FILM ];
}

If(Load_Mode == 0)
  Include "lib/Operator_nodes.pro";
EndIf

Function {
  Y_mat = Y; nu_mat = nu;
  Y[]  = Y_mat;
  nu[] = nu_mat;
  n_out[] = Normal[] * ((Normal[] * XYZ[] >= 0.) ? 1. : -1.);
  If(Load_Mode == 1)
    load_tbl() = ListFromFile[ LoadFile ];
    qn[] = InterpolationLinear[ X[] ]{ load_tbl() };
  Else
    qn[] = OpHat[];
  EndIf
}

Include "lib/Elasticity_axi.pro";
