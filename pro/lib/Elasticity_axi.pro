// Elasticity_axi.pro -- template: axisymmetric linear elasticity in (r, z),
// displacement formulation (thesis Eqs 2.4-2.7 with the axisymmetric strain
// of Eq. 2.17).  x = r, y = z.  Integrals use Jacobian VolAxi / SurAxi, so
// they are per radian (multiply forces by 2 pi).
//
//   e_rr = d_r u_r, e_zz = d_z u_z, e_pp = u_r / r, 2 e_rz = d_z u_r + d_r u_z
//   sigma = 2 G e + (B - 2G/3) tr(e) I,  G = Y/(2(1+nu)), B = Y/(3(1-2nu))
//
// Weak form (K assembled symmetric positive definite):
//   int sigma(u) : e(v) r dr dz = int t . v r ds,   t = -q n on Sur_Load_Mec
//
// The template binds no mesh tags.  The including file defines the groups
//   Vol_Mec (solid), Sur_Load_Mec (pressure-loaded surface),
//   Sur_Clamp_Mec (u = 0), Sur_Fix_r_Mec (u_r = 0: the axis r = 0),
//   Sur_Fix_z_Mec (u_z = 0: rollers), Sur_Out_Mec (surface whose nodal
//   displacement is printed); unused groups may stay empty.
// the functions Y[], nu[] (in Vol_Mec) and qn[] (normal pressure [Pa],
// positive = compressive, on Sur_Load_Mec), and n_out[] (unit outward normal).
//
// Resolutions:
//   Elasticity_axi   one solve with the load qn[]; prints the surface
//                    displacement table and the applied axial force.
//   Operator_axi     the elastic surface operator: for every node j of
//                    Sur_Load_Mec a unit load in its hat function (piecewise
//                    linear in r over the nodes, listed in the file
//                    OperatorNodes, "count, then j r_j" pairs), one
//                    factorisation, one right-hand side per node.

DefineConstant[
  FE_Order = {2, Choices{1 = "P1", 2 = "P2"}, Name "Input/FE/1Element order"},
  ResDir = {"", Name "Input/FE/2Output directory", Visible 0},
  N_OpNodes = {0, Name "Input/FE/3Operator nodes", Visible 0},
  OpNodesFile = {"opnodes.txt", Name "Input/FE/4Operator node table", Visible 0},
  Flag_Tables = {1, Name "Input/FE/5Write surface tables", Visible 0}
];

Group {
  DefineGroup[ Vol_Mec, Sur_Load_Mec, Sur_Clamp_Mec, Sur_Fix_r_Mec, Sur_Fix_z_Mec, Sur_Out_Mec ];
  Dom_Mec = Region[ {Vol_Mec, Sur_Load_Mec, Sur_Out_Mec} ];
}

Function {
  DefineFunction[ Y, nu, qn, n_out ];
  lam[] = Y[] * nu[] / ((1. + nu[]) * (1. - 2. * nu[]));   // Lame lambda [Pa]
  mu[]  = Y[] / (2. * (1. + nu[]));                         // shear modulus G [Pa]
  a2[]  = lam[] + 2. * mu[];
  // in-plane parts of the stiffness (rows: test gradient, columns: trial gradient)
  C_rr[] = Tensor[ a2[], 0, 0,   0, mu[], 0,   0, 0, 0 ];
  C_rz[] = Tensor[ 0, lam[], 0,  mu[], 0, 0,   0, 0, 0 ];
  C_zr[] = Tensor[ 0, mu[], 0,   lam[], 0, 0,  0, 0, 0 ];
  C_zz[] = Tensor[ mu[], 0, 0,   0, a2[], 0,   0, 0, 0 ];
}

Constraint {
  { Name Displacement_r_Mec;
    Case { { Region Sur_Clamp_Mec; Value 0.; } { Region Sur_Fix_r_Mec; Value 0.; } } }
  { Name Displacement_z_Mec;
    Case { { Region Sur_Clamp_Mec; Value 0.; } { Region Sur_Fix_z_Mec; Value 0.; } } }
}

Jacobian {
  { Name Vol_Axi_Mec; Case { { Region All; Jacobian VolAxi; } } }
  { Name Sur_Axi_Mec; Case { { Region All; Jacobian SurAxi; } } }
}

Integration {
  { Name Int_Mec;
    Case { { Type Gauss;
      Case {
        { GeoElement Point; NumberOfPoints 1; }
        { GeoElement Line; NumberOfPoints 4; }      // exact for (hat in r) x P2 x r
        { GeoElement Triangle; NumberOfPoints 7; }  // hoop terms carry 1/r
        { GeoElement Quadrangle; NumberOfPoints 9; }
      } } }
  }
}

FunctionSpace {
  { Name H_ur_Mec; Type Form0;
    BasisFunction {
      { Name sr; NameOfCoef urn; Function BF_Node; Support Dom_Mec; Entity NodesOf[ All ]; }
      If(FE_Order == 2)
        { Name sr2; NameOfCoef urn2; Function BF_Node_2E; Support Dom_Mec; Entity EdgesOf[ All ]; }
      EndIf
    }
    Constraint {
      { NameOfCoef urn; EntityType NodesOf; NameOfConstraint Displacement_r_Mec; }
      If(FE_Order == 2)
        { NameOfCoef urn2; EntityType EdgesOf; NameOfConstraint Displacement_r_Mec; }
      EndIf
    }
  }
  { Name H_uz_Mec; Type Form0;
    BasisFunction {
      { Name sz; NameOfCoef uzn; Function BF_Node; Support Dom_Mec; Entity NodesOf[ All ]; }
      If(FE_Order == 2)
        { Name sz2; NameOfCoef uzn2; Function BF_Node_2E; Support Dom_Mec; Entity EdgesOf[ All ]; }
      EndIf
    }
    Constraint {
      { NameOfCoef uzn; EntityType NodesOf; NameOfConstraint Displacement_z_Mec; }
      If(FE_Order == 2)
        { NameOfCoef uzn2; EntityType EdgesOf; NameOfConstraint Displacement_z_Mec; }
      EndIf
    }
  }
}

Formulation {
  { Name Elasticity_axi; Type FemEquation;
    Quantity {
      { Name ur; Type Local; NameOfSpace H_ur_Mec; }
      { Name uz; Type Local; NameOfSpace H_uz_Mec; }
    }
    Equation {
      // in-plane terms
      Integral { [ C_rr[] * Dof{d ur}, {d ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ C_rz[] * Dof{d uz}, {d ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ C_zr[] * Dof{d ur}, {d uz} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ C_zz[] * Dof{d uz}, {d uz} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      // hoop strain u_r / r (missing from the stock template)
      Integral { [ Vector[lam[] / X[], 0, 0] * Dof{ur}, {d ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ Vector[lam[] / X[], 0, 0] * Dof{d ur}, {ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ a2[] / (X[] * X[]) * Dof{ur}, {ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ Vector[0, lam[] / X[], 0] * Dof{d uz}, {ur} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      Integral { [ Vector[0, lam[] / X[], 0] * Dof{ur}, {d uz} ]; In Vol_Mec; Jacobian Vol_Axi_Mec; Integration Int_Mec; }
      // pressure load: t = -qn n_out, weak form term -t.v
      Integral { [ qn[] * CompX[n_out[]], {ur} ]; In Sur_Load_Mec; Jacobian Sur_Axi_Mec; Integration Int_Mec; }
      Integral { [ qn[] * CompY[n_out[]], {uz} ]; In Sur_Load_Mec; Jacobian Sur_Axi_Mec; Integration Int_Mec; }
    }
  }
}

Resolution {
  { Name Elasticity_axi;
    System { { Name A_Mec; NameOfFormulation Elasticity_axi; } }
    Operation {
      Generate[A_Mec]; Solve[A_Mec]; SaveSolution[A_Mec];
      PostOperation[Elasticity_axi];
    }
  }
  { Name Operator_axi;
    System { { Name A_Mec; NameOfFormulation Elasticity_axi; } }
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

PostProcessing {
  { Name Elasticity_axi; NameOfFormulation Elasticity_axi;
    Quantity {
      { Name u; Value { Term { [ Vector[{ur}, {uz}, 0] ]; In Vol_Mec; Jacobian Vol_Axi_Mec; } } }
      { Name ur; Value { Term { [ {ur} ]; In Dom_Mec; Jacobian Vol_Axi_Mec; } } }
      { Name uz; Value { Term { [ {uz} ]; In Dom_Mec; Jacobian Vol_Axi_Mec; } } }
      { Name u_surf; Value { Term { [ Vector[{ur}, {uz}, 0] ]; In Sur_Out_Mec; Jacobian Sur_Axi_Mec; } } }
      // axial force of the load per radian: int qn n_z r ds  [N/rad]
      { Name Fz_load; Value { Integral { [ qn[] * CompY[n_out[]] ];
          In Sur_Load_Mec; Jacobian Sur_Axi_Mec; Integration Int_Mec; } } }
    }
  }
}

PostOperation {
  { Name Elasticity_axi; NameOfPostProcessing Elasticity_axi;
    Operation {
      Print[ u_surf, OnElementsOf Sur_Out_Mec, Format NodeTable, File StrCat[ResDir, "u_surf.txt"] ];
      Print[ Fz_load[Sur_Load_Mec], OnGlobal, Format Table, File StrCat[ResDir, "fz_load.txt"] ];
      Print[ u, OnElementsOf Vol_Mec, Format NodeTable, File StrCat[ResDir, "u_vol.txt"] ];
    }
  }
  { Name Operator_axi; NameOfPostProcessing Elasticity_axi;
    Operation {
      Print[ u_surf, OnElementsOf Sur_Out_Mec, Format NodeTable, File >> StrCat[ResDir, "op_cols.txt"] ];
      Print[ Fz_load[Sur_Load_Mec], OnGlobal, Format Table, File >> StrCat[ResDir, "op_fz.txt"] ];
    }
  }
}
