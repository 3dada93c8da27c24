// Surface_load_axi.pro -- the film load on an axisymmetric body, shared by
// hemisphere_axi.pro and substrate_axi.pro.  The including file defines the
// tags VOL_MEC, SUR_FILM, SUR_BASE, SUR_AXIS of its mesh before it includes
// this file, then Y[], nu[] and the outward normal n_out[], then includes
// lib/Elasticity_axi.pro.
//
// Loads (qn: normal pressure [Pa], positive pushes into the solid):
//   Load_Mode = 0  unit hat load of operator node $OpNode (resolution Operator_axi)
//   Load_Mode = 1  table (r, q) read from LoadFile ("count, then r q pairs"),
//                  linearly interpolated in r (resolution Elasticity_axi)

DefineConstant[
  Load_Mode = {0, Choices{0 = "operator hat loads", 1 = "load table"}, Name "Input/Load/1Mode"},
  LoadFile = {"load.txt", Name "Input/Load/2Load table (r q)", Visible 0}
];

Group {
  Vol_Mec       = Region[ VOL_MEC ];
  Sur_Load_Mec  = Region[ SUR_FILM ];   // the film presses here
  Sur_Clamp_Mec = Region[ SUR_BASE ];   // clamped (the lens's base, the substrate's support)
  Sur_Fix_r_Mec = Region[ SUR_AXIS ];   // u_r = 0 on the axis
  Sur_Fix_z_Mec = Region[ {} ];
  Sur_Out_Mec   = Region[ SUR_FILM ];   // where the displacement is read
}

If(Load_Mode == 0)
  Include "Operator_nodes.pro";
EndIf

Function {
  If(Load_Mode == 1)
    load_tbl() = ListFromFile[ LoadFile ];
    qn[] = InterpolationLinear[ X[] ]{ load_tbl() };
  Else
    qn[] = OpHat[];
  EndIf
}
