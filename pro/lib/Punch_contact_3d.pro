// Punch_contact_3d.pro -- loading protocol: a rigid frictionless punch
// pressed into a 3-D elastic body under load stepping, with an optional
// frictionless penalty contact against a rigid plane (thesis Eq. 4.5), on
// the template Elasticity.pro (Flag_Axi = 0), which it includes.  Used by
// pillar_cell.pro (thesis section 4.3.2).
//
// The including file binds its tags to the template's groups, with
//   Sur_Imposed_Mec  the punch: u_z = -Delta * $Load (frictionless)
//   Sur_Contact_Mec  the surface that may touch the rigid plane
//                    z = Gap - Delta * $Load, i.e. at a fixed height Gap
//                    above the punch: pressure p = C_f w^(3/2),
//                    w = u_z - that height
//   Vol_Skin_Mec     elements whose stress the C layer reads (those
//                    touching the punch)
// and sets Y_Mec, nu_Mec, then includes this file.
//
// Resolution Elasticity_3d: $Load from 0 to 1 in N_Steps steps (without
// contact the problem is linear: one step, one solve), optionally after a
// first step straight to Load_Start, the increments growing by Load_Growth
// a step; each step by Newton (GenerateJac / SolveJac) until |dx| / |x| <
// Tol_NL; a step that does not converge in Max_NL iterations is retried
// from the last converged state with half the increment (at most Max_Cut
// halvings a step; after a converged step the increment doubles back
// towards 1/N_Steps).  After each converged step it appends to ResDir:
//   steps.txt        step, $Load, Newton iterations, last relative increment
//   newton.txt       every Newton iteration: $Load, iteration, |dx|/|x|
//   S_skin.txt       ElementTable of the stress row (s_zx, s_zy, s_zz) on
//                    Vol_Skin_Mec (the punch force, in C), one block a step
//   u_out.txt        NodeTable of u on Sur_Out_Mec, one block a step
// and at the end status.txt: "converged 1" or "converged 0" and the load
// reached.  PostOperation Fields_3d (the first: ONELAB's default) shows u
// as a view and writes energy.txt, the strain energy W of the body at the
// last load [J]: without contact W = F Delta / 2, a route to the punch
// force independent of the C layer's skin-stress integral.

DefineConstant[
  Delta = {1e-6, Name "Input/Load/1Punch displacement [m]"},
  Flag_Contact = {0, Choices{0 = "no contact (model 1)", 1 = "penalty contact (model 2)"},
                  Name "Input/Load/2Contact"},
  Gap = {7e-6, Name "Input/Load/3Contact plane height above the punch [m]"},
  C_f = {1e17, Name "Input/Load/4Contact stiffness C_f [Pa m^-3/2]"},
  N_Steps = {Flag_Contact ? 10 : 1, Name "Input/FE/3Load steps"},   // linear without contact: one step
  Load_Start = {0, Name "Input/FE/3aFirst step straight to this load (0: none)"},
  Load_Growth = {1, Name "Input/FE/3bGrowth of the load increment per step"},
  Tol_NL = {1e-8, Name "Input/FE/4Newton tolerance |dx|/|x|"},
  Max_NL = {30, Name "Input/FE/5Newton iterations per step"},
  Max_Cut = {8, Name "Input/FE/6Step halvings"}
];
Flag_Axi = 0;

Group {
  DefineGroup[ Vol_Skin_Mec ];
}

Function {
  u_imposed[] = -Delta * $Load;
  // contact: w = u_z - (Gap - Delta $Load), p = C_f w^(3/2) for w > 0
  pen_w[] = $1 - (Gap - Delta * $Load);
  p_c[] = (pen_w[$1] > 0) ? C_f * pen_w[$1]^1.5 : 0;
  dp_c[] = (pen_w[$1] > 0) ? 1.5 * C_f * Sqrt[pen_w[$1]] : 0;
}

Include "Elasticity.pro";

Resolution {
  { Name Elasticity_3d;
    System { { Name A_Mec; NameOfFormulation Elasticity_Mec; } }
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
        UpdateConstraint[ A_Mec, Sur_Imposed_Mec, Assign ];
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

PostOperation {
  { Name Fields_3d; NameOfPostProcessing Elasticity_Mec;
    Operation {
      Print[ u, OnElementsOf Vol_Mec, File StrCat[ ResDir, "u.pos" ] ];
      Print[ energy[ Vol_Mec ], OnGlobal, Format Table, File StrCat[ ResDir, "energy.txt" ] ];
    }
  }
  { Name Elasticity_3d_Step; NameOfPostProcessing Elasticity_Mec;
    Operation {
      Print[ s_z, OnElementsOf Vol_Skin_Mec, Format ElementTable, File > StrCat[ ResDir, "S_skin.txt" ] ];
      Print[ u, OnElementsOf Sur_Out_Mec, Format NodeTable, File > StrCat[ ResDir, "u_out.txt" ] ];
    }
  }
}
