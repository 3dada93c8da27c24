// Surface_load_axi.pro -- loading protocol: the film load on an
// axisymmetric elastic body (hemisphere_axi.pro, substrate_axi.pro), on
// the template Elasticity.pro (Flag_Axi = 1), which it includes.
//
// The including file binds its mesh tags to the template's groups (Vol_Mec,
// Sur_Load_Mec: where the film presses, Sur_Clamp_Mec, Sur_Fix_x_Mec: the
// axis, Sur_Out_Mec: where the displacement is read), sets Y_Mec, nu_Mec
// and the outward normal n_out[], then includes this file.
//
// Loads (qn: normal pressure [Pa], positive pushes into the solid):
//   Load_Mode = 0  unit hat load of operator node $OpNode (resolution
//                  Operator_axi): for every node j of Sur_Load_Mec a unit
//                  load in its hat function (piecewise linear in r over the
//                  nodes listed in OpNodesFile, "count, then j r_j" pairs),
//                  one factorisation, one right-hand side per node; appends
//                  each column to op_cols.txt and its applied force to op_fz.txt
//   Load_Mode = 1  table (r, q) read from LoadFile ("r q" pairs, one a
//                  line), linearly interpolated in r (resolution
//                  Elasticity_axi): one solve, writes u_surf.txt (surface
//                  displacement), fz_load.txt (applied axial force per
//                  radian), u_vol.txt (the displacement of the whole solid)
//   Load_Mode = 2  qn[] defined by the including file (resolution
//                  Elasticity_axi, the same outputs, and the views of
//                  PostOperation Fields_axi, u_centre.txt: the displacement at
//                  the model's (X_Centre, Y_Centre)); the model files' default,
//                  their problem alone (the C layer always sets the mode)

DefineConstant[
  Load_Mode = {0, Choices{0 = "operator hat loads", 1 = "load table", 2 = "qn[] of the model file"}, Name "Input/Load/1Mode"},
  LoadFile = {"load.txt", Name "Input/Load/2Load table (r q)", Visible 0},
  N_OpNodes = {0, Name "Input/FE/3Operator nodes", Visible 0}
];
Flag_Axi = 1;
DefineConstant[ X_Centre = 0, Y_Centre = 0 ];   // Fields_axi's point (the model file may set it)

If(Load_Mode == 0)
  Include "Operator_nodes.pro";
EndIf

Function {
  If(Load_Mode == 1)
    load_tbl() = ListFromFile[ LoadFile ];
    qn[] = InterpolationLinear[ X[] ]{ load_tbl() };
  ElseIf(Load_Mode == 0)
    qn[] = OpHat[];
  EndIf
}

Include "Elasticity.pro";

Resolution {
  { Name Elasticity_axi;
    System { { Name A_Mec; NameOfFormulation Elasticity_Mec; } }
    Operation {
      Generate[A_Mec]; Solve[A_Mec]; SaveSolution[A_Mec];
      PostOperation[Elasticity_axi];
    }
  }
  { Name Operator_axi;
    System { { Name A_Mec; NameOfFormulation Elasticity_Mec; } }
    Operation {
      Evaluate[ $OpNode = 1 ];
      Generate[A_Mec]; Solve[A_Mec];
      PostOperation[Operator_axi];
      While[ $OpNode < N_OpNodes ] {
        Evaluate[ $OpNode = $OpNode + 1 ];
        GenerateRHSGroup[A_Mec, Sur_Load_Mec]; SolveAgain[A_Mec];
        PostOperation[Operator_axi];
      }
    }
  }
}

PostOperation {
  // the fields as gmsh views (the GUI shows them after Run) and the
  // displacement at the load's centre (X_Centre, Y_Centre from the model file)
  { Name Fields_axi; NameOfPostProcessing Elasticity_Mec;
    Operation {
      Print[ u, OnElementsOf Vol_Mec, File StrCat[ResDir, "u.pos"] ];
      Print[ q, OnElementsOf Sur_Load_Mec, File StrCat[ResDir, "q.pos"] ];
      Print[ u, OnPoint {X_Centre, Y_Centre, 0}, Format Table, File StrCat[ResDir, "u_centre.txt"] ];
    }
  }
  { Name Elasticity_axi; NameOfPostProcessing Elasticity_Mec;
    Operation {
      Print[ u_surf, OnElementsOf Sur_Out_Mec, Format NodeTable, File StrCat[ResDir, "u_surf.txt"] ];
      Print[ Fz_load[Sur_Load_Mec], OnGlobal, Format Table, File StrCat[ResDir, "fz_load.txt"] ];
      Print[ u, OnElementsOf Vol_Mec, Format NodeTable, File StrCat[ResDir, "u_vol.txt"] ];
    }
  }
  { Name Operator_axi; NameOfPostProcessing Elasticity_Mec;
    Operation {
      Print[ u_surf, OnElementsOf Sur_Out_Mec, Format NodeTable, File >> StrCat[ResDir, "op_cols.txt"] ];
      Print[ Fz_load[Sur_Load_Mec], OnGlobal, Format Table, File >> StrCat[ResDir, "op_fz.txt"] ];
    }
  }
}
