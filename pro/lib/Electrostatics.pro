// Electrostatics.pro -- template: the electric potential V of thesis ch. 5
// in 3-D or axisymmetric (r, z) (Flag_Axi = 1: Jacobian VolAxi, integrals
// per radian).
//
//   model 0  electrostatics, Eq. 5.1 (rho = 0):  div(eps0 epsr grad V) = 0
//   model 1  steady conduction, Eq. 5.3:         div(sigma grad V) = 0,
//            plus the surface conductivity of Eq. 5.4 on Sur_S_Ele
//            (int sigma_s grad_t V . grad_t V' over the surface)
//   model 2  model 1 with a field-dependent conductivity sigma_E[{d v}]
//            (thesis Eq. 5.5): Newton iterations (GenerateJac/SolveJac with
//            the JacNL term of dsigma_E[] = sigma'(|E|)/|E|; a plain
//            Generate/Solve IterativeLoop stops after one iteration),
//            relaxation Relax_NL, until the relative increment is below
//            Tol_NL.  (Picard, without the JacNL term, oscillated where
//            sigma' |E| / sigma exceeds ~1/Relax_NL.)
//
// E = -grad V, D = eps0 epsr E in every model (the Maxwell stress of
// Eq. 5.6 uses D and E of the potential that was solved for).
//
// The template binds no mesh tags.  The including file defines the groups
//   Vol_Ele (every volume), Sur_V0_Ele, Sur_Vp_Ele, Sur_Vn_Ele (Dirichlet
//   surfaces at V = 0, +V_p and -V_n),
//   Sur_S_Ele (surface-conducting surfaces; may be empty),
//   Vol_Skin_Ele (elements whose fields the C layer reads: those touching
//   the body whose force it computes, e.g. ElementsOf[Air, OnOneSideOf Lens]),
// and the functions epsr[], sigma[] (model 1), sigma_E[] (model 2: a
// function of the field vector, called as sigma_E[{d v}], and its
// derivative dsigma_E[{d v}] = (d sigma / d|E|) / |E|), sigma_s[].
//
// Resolution Electrostatics_V: solves, then writes to ResDir
//   E_skin.txt   Format ElementTable of E on Vol_Skin_Ele
//   energy.txt   W = 1/2 int D . E over Vol_Ele [J] (per radian if axisymmetric)
// with -pos Ele_Views the potential and the field as gmsh views (v.pos,
// e.pos), and with -pos Ele_Fields the whole fields (V_nodes.txt, E_cells.txt,
// epsr_cells.txt, sigma_cells.txt) for scripts/electro_xdmf.py.
// (model 2: getdp's log reports "IterativeLoop converged (N iterations,
// residual R)", read by csrc/electro.c)

DefineConstant[
  Flag_Axi = {0, Choices{0 = "3-D", 1 = "axisymmetric"}, Name "Input/FE/0Geometry"},
  FE_Order = {1, Choices{1 = "P1", 2 = "P2"}, Name "Input/FE/1Element order"},
  Model_Ele = {0, Choices{0 = "electrostatic", 1 = "conduction", 2 = "field-dependent conduction"},
               Name "Input/FE/2Model"},
  Tol_NL = {1e-6, Name "Input/FE/3Nonlinear tolerance"},
  Relax_NL = {0.5, Name "Input/FE/4Nonlinear relaxation"},
  Max_NL = {100, Name "Input/FE/5Nonlinear iterations"},
  ResDir = {"", Name "Input/FE/6Output directory", Visible 0},
  V_p = {1000., Name "Input/Electrodes/1Positive electrode potential [V]"},
  V_n = {1000., Name "Input/Electrodes/2Negative electrode potential is -V_n [V]"}
];

Group {
  DefineGroup[ Vol_Ele, Sur_V0_Ele, Sur_Vp_Ele, Sur_Vn_Ele, Sur_S_Ele, Vol_Skin_Ele ];
  Dom_Ele = Region[ {Vol_Ele, Sur_S_Ele} ];
}

Function {
  DefineFunction[ epsr, sigma, sigma_E, dsigma_E, sigma_s ];
  eps0 = 8.8541878128e-12;
}

Constraint {
  { Name Potential_Ele;
    Case { { Region Sur_V0_Ele; Value 0.; } { Region Sur_Vp_Ele; Value V_p; } { Region Sur_Vn_Ele; Value -V_n; } } }
  // the P2 edge functions (BF_Node_2E) are hierarchical: their coefficients
  // are the deviation from the linear interpolant, 0 for constant potentials
  { Name Potential_Ele_2E;
    Case { { Region Sur_V0_Ele; Value 0.; } { Region Sur_Vp_Ele; Value 0.; } { Region Sur_Vn_Ele; Value 0.; } } }
}

Jacobian {
  { Name Vol_Ele_J;
    Case {
      If(Flag_Axi)
        { Region All; Jacobian VolAxi; }
      Else
        { Region All; Jacobian Vol; }
      EndIf
    } }
  { Name Sur_Ele_J;
    Case {
      If(Flag_Axi)
        { Region All; Jacobian SurAxi; }
      Else
        { Region All; Jacobian Sur; }
      EndIf
    } }
}

Integration {
  { Name Int_Ele;
    Case { { Type Gauss;
      Case {
        { GeoElement Point; NumberOfPoints 1; }
        { GeoElement Line; NumberOfPoints 3; }
        { GeoElement Triangle; NumberOfPoints 6; }
        { GeoElement Quadrangle; NumberOfPoints 9; }
        { GeoElement Tetrahedron; NumberOfPoints 4; }
        { GeoElement Prism; NumberOfPoints 9; }
      } } }
  }
}

FunctionSpace {
  { Name H_v_Ele; Type Form0;
    BasisFunction {
      { Name sn; NameOfCoef vn; Function BF_Node; Support Dom_Ele; Entity NodesOf[ All ]; }
      If(FE_Order == 2)
        { Name sn2; NameOfCoef vn2; Function BF_Node_2E; Support Dom_Ele; Entity EdgesOf[ All ]; }
      EndIf
    }
    Constraint {
      { NameOfCoef vn; EntityType NodesOf; NameOfConstraint Potential_Ele; }
      If(FE_Order == 2)
        { NameOfCoef vn2; EntityType EdgesOf; NameOfConstraint Potential_Ele_2E; }
      EndIf
    }
  }
}

Formulation {
  { Name Potential_Ele; Type FemEquation;
    Quantity { { Name v; Type Local; NameOfSpace H_v_Ele; } }
    Equation {
      If(Model_Ele == 0)
        Integral { [ eps0 * epsr[] * Dof{d v}, {d v} ]; In Vol_Ele; Jacobian Vol_Ele_J; Integration Int_Ele; }
      ElseIf(Model_Ele == 1)
        Integral { [ sigma[] * Dof{d v}, {d v} ]; In Vol_Ele; Jacobian Vol_Ele_J; Integration Int_Ele; }
        Integral { [ sigma_s[] * Dof{d v}, {d v} ]; In Sur_S_Ele; Jacobian Sur_Ele_J; Integration Int_Ele; }
      Else
        Integral { [ sigma_E[{d v}] * Dof{d v}, {d v} ]; In Vol_Ele; Jacobian Vol_Ele_J; Integration Int_Ele; }
        // Newton: d(sigma(|g|) g)/dg = sigma I + sigma'(|g|)/|g| g g^T, g = grad V
        Integral { JacNL[ dsigma_E[{d v}] * SquDyadicProduct[{d v}] * Dof{d v}, {d v} ];
                   In Vol_Ele; Jacobian Vol_Ele_J; Integration Int_Ele; }
        Integral { [ sigma_s[] * Dof{d v}, {d v} ]; In Sur_S_Ele; Jacobian Sur_Ele_J; Integration Int_Ele; }
      EndIf
    }
  }
}

Resolution {
  { Name Electrostatics_V;
    System { { Name A; NameOfFormulation Potential_Ele; } }
    Operation {
      If(Model_Ele < 2)
        Generate[ A ]; Solve[ A ];
      Else
        // from V = 0 (sigma at zero field), Newton on the increment
        InitSolution[ A ];
        IterativeLoop[ Max_NL, Tol_NL, Relax_NL ] {
          GenerateJac[ A ]; SolveJac[ A ];
        }
      EndIf
      SaveSolution[ A ];
      PostOperation[ Ele_Out ];
    }
  }
}

PostProcessing {
  { Name Ele_Post; NameOfFormulation Potential_Ele;
    Quantity {
      { Name v; Value { Term { [ {v} ]; In Vol_Ele; Jacobian Vol_Ele_J; } } }
      { Name e; Value { Term { [ -{d v} ]; In Vol_Ele; Jacobian Vol_Ele_J; } } }
      { Name epsr; Value { Term { [ epsr[] ]; In Vol_Ele; Jacobian Vol_Ele_J; } } }
      { Name sigma;
        Value {
          If(Model_Ele == 2)
            Term { [ sigma_E[{d v}] ]; In Vol_Ele; Jacobian Vol_Ele_J; }
          Else
            Term { [ sigma[] ]; In Vol_Ele; Jacobian Vol_Ele_J; }
          EndIf
        } }
      { Name energy;
        Value { Integral { [ 0.5 * eps0 * epsr[] * SquNorm[ {d v} ] ]; In Vol_Ele;
                           Jacobian Vol_Ele_J; Integration Int_Ele; } } }
    }
  }
}

PostOperation {
  // the potential and the field as gmsh views (the first: ONELAB's default)
  { Name Ele_Views; NameOfPostProcessing Ele_Post;
    Operation {
      Print[ v, OnElementsOf Vol_Ele, File StrCat[ ResDir, "v.pos" ] ];
      Print[ e, OnElementsOf Vol_Ele, File StrCat[ ResDir, "e.pos" ] ];
    }
  }
  { Name Ele_Out; NameOfPostProcessing Ele_Post;
    Operation {
      Print[ e, OnElementsOf Vol_Skin_Ele, Format ElementTable, File StrCat[ ResDir, "E_skin.txt" ] ];
      Print[ energy[ Vol_Ele ], OnGlobal, Format Table, File StrCat[ ResDir, "energy.txt" ] ];
    }
  }
  // the whole fields, for ParaView (getdp ... -pos Ele_Fields; converted by
  // scripts/electro_xdmf.py): V at the mesh nodes (P2: at the vertices),
  // E, eps_r and (conduction models) sigma at each element's barycentre
  { Name Ele_Fields; NameOfPostProcessing Ele_Post;
    Operation {
      Print[ v, OnElementsOf Vol_Ele, Format NodeTable, File StrCat[ ResDir, "V_nodes.txt" ] ];
      Print[ e, OnElementsOf Vol_Ele, Depth 0, Format ElementTable, File StrCat[ ResDir, "E_cells.txt" ] ];
      Print[ epsr, OnElementsOf Vol_Ele, Depth 0, Format ElementTable, File StrCat[ ResDir, "epsr_cells.txt" ] ];
      If(Model_Ele > 0)
        Print[ sigma, OnElementsOf Vol_Ele, Depth 0, Format ElementTable, File StrCat[ ResDir, "sigma_cells.txt" ] ];
      EndIf
    }
  }
}
