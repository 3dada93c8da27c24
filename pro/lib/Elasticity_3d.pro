// Elasticity_3d.pro -- template: 3-D linear elasticity (thesis Eq. 4.1),
// displacement formulation, with an optional frictionless penalty contact
// against a rigid plane (thesis Eq. 4.5) solved by Newton iterations under
// load stepping.
//
//   sigma = lambda tr(e) I + 2 mu e,  lambda = Y nu / ((1 + nu)(1 - 2 nu)),
//   mu = Y / (2 (1 + nu));  int sigma(u) : e(v) dV = (contact) + (penalties)
//
// Displacements ux, uy, uz are three scalar spaces (P1, or P2 with
// hierarchical edge functions: their coefficients are deviations from the
// linear interpolant, so constant Dirichlet values constrain them to 0).
//
// The template binds no mesh tags.  The including file defines the groups
//   Vol_Mec (solid), Sur_Fix_x_Mec / Sur_Fix_y_Mec / Sur_Fix_z_Mec
//   (u_x, u_y, u_z = 0: mirror planes, supports), Sur_Punch_Mec (u_z =
//   -Delta * $Load: a rigid frictionless punch), Sur_Diag_Mec (a mirror
//   plane with normal (1, -1, 0)/sqrt 2: u . n = 0 by a penalty, GetDP
//   constraints cannot state it), Sur_Contact_Mec (surface that may touch
//   the rigid plane z = Gap - Delta * $Load, i.e. at a fixed height
//   Gap above the punch: pressure p = C_f w^(3/2), w = u_z - that height),
//   Vol_Skin_Mec (elements whose stress the C layer reads: those touching
//   the punch), Sur_Out_Mec (surface whose displacement is printed),
// and the constants Y_Mec, nu_Mec (one homogeneous material).
//
// Resolution Elasticity_3d: $Load from 0 to 1 in N_Steps steps (model 1,
// no contact, is linear: one step, one solve), optionally after a first
// step straight to Load_Start, the increments growing by Load_Growth a
// step; each step by Newton (GenerateJac /
// SolveJac) until |dx| / |x| < Tol_NL; a step that does not converge in
// Max_NL iterations is retried from the last converged state with half the
// increment (at most Max_Cut halvings a step; after a converged step the
// increment doubles back towards 1/N_Steps).  After each converged step it
// appends to ResDir:
//   steps.txt        step, $Load, Newton iterations, last relative increment
//   newton.txt       every Newton iteration: $Load, iteration, |dx|/|x|
//   S_skin.txt       ElementTable of the stress row (s_zx, s_zy, s_zz) on
//                    Vol_Skin_Mec (the punch force, in C), one block a step
//   u_out.txt        NodeTable of u on Sur_Out_Mec, one block a step
// and at the end status.txt: "converged 1" or "converged 0" and the load
// reached.

DefineConstant[
  FE_Order = {2, Choices{1 = "P1", 2 = "P2"}, Name "Input/FE/1Element order"},
  ResDir = {"", Name "Input/FE/2Output directory", Visible 0},
  Delta = {1e-6, Name "Input/Load/1Punch displacement [m]"},
  Flag_Contact = {0, Choices{0 = "no contact (model 1)", 1 = "penalty contact (model 2)"},
                  Name "Input/Load/2Contact"},
  Gap = {7e-6, Name "Input/Load/3Contact plane height above the punch [m]"},
  C_f = {1e17, Name "Input/Load/4Contact stiffness C_f [Pa m^-3/2]"},
  N_Steps = {10, Name "Input/FE/3Load steps"},
  Load_Start = {0, Name "Input/FE/3aFirst step straight to this load (0: none)"},
  Load_Growth = {1, Name "Input/FE/3bGrowth of the load increment per step"},
  Tol_NL = {1e-8, Name "Input/FE/4Newton tolerance |dx|/|x|"},
  Max_NL = {30, Name "Input/FE/5Newton iterations per step"},
  Max_Cut = {8, Name "Input/FE/6Step halvings"},
  Pen_Diag = {1e6, Name "Input/FE/7Diagonal mirror penalty [Y / L_Ref]"},
  L_Ref = {1e-6, Name "Input/FE/8Penalty length [m]"}
];

lam_c = Y_Mec * nu_Mec / ((1. + nu_Mec) * (1. - 2. * nu_Mec));
mu_c = Y_Mec / (2. * (1. + nu_Mec));
a2_c = lam_c + 2. * mu_c;

Group {
  DefineGroup[ Vol_Mec, Sur_Fix_x_Mec, Sur_Fix_y_Mec, Sur_Fix_z_Mec, Sur_Punch_Mec, Sur_Diag_Mec,
               Sur_Contact_Mec, Vol_Skin_Mec, Sur_Out_Mec ];
  Dom_Mec = Region[ {Vol_Mec, Sur_Diag_Mec, Sur_Contact_Mec, Sur_Out_Mec} ];
}

Function {
  // one homogeneous material: constants, so that the assembly does not
  // evaluate nested functions at every basis pair (3x faster)
  lam[] = lam_c;
  mu[] = mu_c;
  a2[] = a2_c;
  // B_ij (rows: gradient of the test component i, columns: gradient of the
  // trial component j): B_ij[k][l] = lam d_ik d_jl + mu d_ij d_kl + mu d_il d_jk
  B_xx[] = Tensor[ a2[], 0, 0,  0, mu[], 0,  0, 0, mu[] ];
  B_yy[] = Tensor[ mu[], 0, 0,  0, a2[], 0,  0, 0, mu[] ];
  B_zz[] = Tensor[ mu[], 0, 0,  0, mu[], 0,  0, 0, a2[] ];
  B_xy[] = Tensor[ 0, lam[], 0,  mu[], 0, 0,  0, 0, 0 ];
  B_yx[] = Tensor[ 0, mu[], 0,  lam[], 0, 0,  0, 0, 0 ];
  B_xz[] = Tensor[ 0, 0, lam[],  0, 0, 0,  mu[], 0, 0 ];
  B_zx[] = Tensor[ 0, 0, mu[],  0, 0, 0,  lam[], 0, 0 ];
  B_yz[] = Tensor[ 0, 0, 0,  0, 0, lam[],  0, mu[], 0 ];
  B_zy[] = Tensor[ 0, 0, 0,  0, 0, mu[],  0, lam[], 0 ];
  // the stress row z: (s_zx, s_zy, s_zz) from the three gradients
  s_z[] = Vector[ mu[] * (CompZ[$1] + CompX[$3]), mu[] * (CompZ[$2] + CompY[$3]),
                  lam[] * (CompX[$1] + CompY[$2] + CompZ[$3]) + 2 * mu[] * CompZ[$3] ];
  k_diag[] = Pen_Diag * Y_Mec / L_Ref;
  // contact: w = u_z - (Gap - Delta $Load), p = C_f w^(3/2) for w > 0
  pen_w[] = $1 - (Gap - Delta * $Load);
  p_c[] = (pen_w[$1] > 0) ? C_f * pen_w[$1]^1.5 : 0;
  dp_c[] = (pen_w[$1] > 0) ? 1.5 * C_f * Sqrt[pen_w[$1]] : 0;
}

Constraint {
  { Name Ux_Mec; Case { { Region Sur_Fix_x_Mec; Value 0.; } } }
  { Name Uy_Mec; Case { { Region Sur_Fix_y_Mec; Value 0.; } } }
  { Name Uz_Mec;
    Case { { Region Sur_Fix_z_Mec; Value 0.; } { Region Sur_Punch_Mec; Value -Delta * $Load; } } }
  { Name Uz2_Mec;
    Case { { Region Sur_Fix_z_Mec; Value 0.; } { Region Sur_Punch_Mec; Value 0.; } } }
}

Jacobian {
  { Name Vol_Mec_J; Case { { Region All; Jacobian Vol; } } }
  { Name Sur_Mec_J; Case { { Region All; Jacobian Sur; } } }
}

Integration {
  { Name Int_Mec;
    Case { { Type Gauss;
      Case {
        { GeoElement Point; NumberOfPoints 1; }
        { GeoElement Line; NumberOfPoints 3; }
        { GeoElement Triangle; NumberOfPoints 6; }
        { GeoElement Tetrahedron; NumberOfPoints 4; }  // exact for P2 stiffness (degree 2)
      } } }
  }
}

FunctionSpace {
  For c In {0 : 2}
    { Name H_u~{c}; Type Form0;
      BasisFunction {
        { Name s; NameOfCoef un; Function BF_Node; Support Dom_Mec; Entity NodesOf[ All ]; }
        If(FE_Order == 2)
          { Name s2; NameOfCoef un2; Function BF_Node_2E; Support Dom_Mec; Entity EdgesOf[ All ]; }
        EndIf
      }
      Constraint {
        If(c == 0)
          { NameOfCoef un; EntityType NodesOf; NameOfConstraint Ux_Mec; }
          If(FE_Order == 2)
            { NameOfCoef un2; EntityType EdgesOf; NameOfConstraint Ux_Mec; }
          EndIf
        ElseIf(c == 1)
          { NameOfCoef un; EntityType NodesOf; NameOfConstraint Uy_Mec; }
          If(FE_Order == 2)
            { NameOfCoef un2; EntityType EdgesOf; NameOfConstraint Uy_Mec; }
          EndIf
        Else
          { NameOfCoef un; EntityType NodesOf; NameOfConstraint Uz_Mec; }
          If(FE_Order == 2)
            { NameOfCoef un2; EntityType EdgesOf; NameOfConstraint Uz2_Mec; }
          EndIf
        EndIf
      }
    }
  EndFor
}

Formulation {
  { Name Elasticity_3d; Type FemEquation;
    Quantity {
      { Name ux; Type Local; NameOfSpace H_u~{0}; }
      { Name uy; Type Local; NameOfSpace H_u~{1}; }
      { Name uz; Type Local; NameOfSpace H_u~{2}; }
    }
    Equation {
      Integral { [ B_xx[] * Dof{d ux}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_xy[] * Dof{d uy}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_xz[] * Dof{d uz}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_yx[] * Dof{d ux}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_yy[] * Dof{d uy}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_yz[] * Dof{d uz}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_zx[] * Dof{d ux}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_zy[] * Dof{d uy}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B_zz[] * Dof{d uz}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      // the diagonal mirror: k (u . n)(v . n), n = (1, -1, 0)/sqrt 2
      Integral { [ 0.5 * k_diag[] * Dof{ux}, {ux} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      Integral { [ -0.5 * k_diag[] * Dof{uy}, {ux} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      Integral { [ -0.5 * k_diag[] * Dof{ux}, {uy} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      Integral { [ 0.5 * k_diag[] * Dof{uy}, {uy} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      If(Flag_Contact)
        // the plane pushes down with p_c: residual term + int p_c v_z
        Integral { [ p_c[{uz}], {uz} ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { JacNL[ dp_c[{uz}] * Dof{uz}, {uz} ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      EndIf
    }
  }
}

Resolution {
  { Name Elasticity_3d;
    System { { Name A_Mec; NameOfFormulation Elasticity_3d; } }
    Operation {
      CreateDir[ ResDir ];
      DeleteFile[ StrCat[ ResDir, "steps.txt" ] ]; DeleteFile[ StrCat[ ResDir, "newton.txt" ] ];
      DeleteFile[ StrCat[ ResDir, "S_skin.txt" ] ]; DeleteFile[ StrCat[ ResDir, "u_out.txt" ] ];
      // increments: optionally one step to Load_Start, then N_Steps steps to 1
      // growing geometrically by Load_Growth (fine where contact begins)
      Evaluate[ $Load = 0, $Step = 0, $Cuts = 0, $Failed = 0 ];
      Evaluate[ $dNom = (Load_Growth == 1) ? (1 - Load_Start) / N_Steps
                : (1 - Load_Start) * (Load_Growth - 1) / (Exp[ N_Steps * Log[ Load_Growth ] ] - 1) ];
      Evaluate[ $dLoad = (Load_Start > 0) ? Load_Start : $dNom ];
      InitSolution[ A_Mec ];
      CopySolution[ A_Mec, "x_ok" ];
      While[ $Load < 1 - 1e-12 && !$Failed ] {
        Evaluate[ $Load_ok = $Load ];
        Evaluate[ $Load = ($Load + $dLoad < 1) ? $Load + $dLoad : 1 ];
        UpdateConstraint[ A_Mec, Sur_Punch_Mec, Assign ];
        Evaluate[ $It = 0, $Conv = 0, $Inc = 1 ];
        While[ $It < Max_NL && !$Conv ] {
          GenerateJac[ A_Mec ]; SolveJac[ A_Mec ];
          GetNormIncrement[ A_Mec, $dx ]; GetNormSolution[ A_Mec, $xn ];
          Evaluate[ $It = $It + 1, $Inc = $dx / ($xn + 1e-300), $Conv = (!Flag_Contact || $dx / ($xn + 1e-300) < Tol_NL) ];
          Print[ {$Load, $It, $Inc}, Format "load %g: Newton iteration %g, |dx|/|x| = %g" ];
          Print[ {$Load, $It, $Inc}, Format "%.10g %g %.6e", File StrCat[ ResDir, "newton.txt" ] ];
        }
        Test[ $Conv ] {
          // the halvings count per step; the increment grows back to the nominal one
          Evaluate[ $Step = $Step + 1, $Cuts = 0 ];
          Evaluate[ $dNom = ($Step > 1 || Load_Start == 0) ? $dNom * Load_Growth : $dNom ];
          Evaluate[ $dLoad = (2 * $dLoad < $dNom) ? 2 * $dLoad : $dNom ];
          CopySolution[ A_Mec, "x_ok" ];
          Print[ {$Step, $Load, $It, $Inc}, Format "%g %.10g %g %.6e", File StrCat[ ResDir, "steps.txt" ] ];
          PostOperation[ Elasticity_3d_Step ];
        } {
          // back to the last converged state, half the increment
          CopySolution[ "x_ok", A_Mec ];
          Evaluate[ $Load = $Load_ok, $dLoad = $dLoad / 2, $Cuts = $Cuts + 1 ];
          Evaluate[ $Failed = ($Cuts > Max_Cut) ];
        }
      }
      Print[ {!$Failed, $Load}, Format "converged %g load %.10g", File StrCat[ ResDir, "status.txt" ] ];
    }
  }
}

PostProcessing {
  { Name Elasticity_3d; NameOfFormulation Elasticity_3d;
    Quantity {
      { Name u; Value { Term { [ Vector[ {ux}, {uy}, {uz} ] ]; In Dom_Mec; Jacobian Vol_Mec_J; } } }
      { Name s_z; Value { Term { [ s_z[ {d ux}, {d uy}, {d uz} ] ]; In Vol_Mec; Jacobian Vol_Mec_J; } } }
      { Name p_c; Value { Term { [ p_c[ {uz} ] ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; } } }
    }
  }
}

PostOperation {
  { Name Elasticity_3d_Step; NameOfPostProcessing Elasticity_3d;
    Operation {
      Print[ s_z, OnElementsOf Vol_Skin_Mec, Format ElementTable, File > StrCat[ ResDir, "S_skin.txt" ] ];
      Print[ u, OnElementsOf Sur_Out_Mec, Format NodeTable, File > StrCat[ ResDir, "u_out.txt" ] ];
    }
  }
}
