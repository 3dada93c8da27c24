// Elasticity.pro -- template: linear elasticity, displacement formulation,
// axisymmetric (Flag_Axi = 1: thesis Eqs 2.4-2.7 with the strain of
// Eq. 2.17) or 3-D (Flag_Axi = 0: thesis Eq. 4.1), in the way of GetDP's
// own Lib_Elasticity_u.pro: one set of function spaces, Jacobians and
// integration rules, the flag choosing the geometry.
//
//   sigma = lambda tr(e) I + 2 mu e,  lambda = Y nu / ((1 + nu)(1 - 2 nu)),
//   mu = Y / (2 (1 + nu));  int sigma(u) : e(v) dV = int t . v dS + ...
//
// Components: quantities ux, uy (, uz), one scalar space each (P1, or P2
// with hierarchical edge functions: their coefficients are deviations from
// the linear interpolant, so constant Dirichlet values constrain them to 0).
// Axisymmetric: x = r, y = z; ux = u_r, uy = u_z; the strain gains the hoop
// part e_pp = u_r / r; integrals use VolAxi / SurAxi, i.e. they are per
// radian (multiply forces by 2 pi).  "Vertical" is y in axi, z in 3-D.
//
// The template binds no mesh tags.  The including file defines
//   Flag_Axi (default 0), Y_Mec, nu_Mec (one homogeneous material: constants,
//   so that the assembly does not evaluate nested functions at every basis
//   pair, 3x faster in 3-D),
// the groups (unused ones may stay undefined: they are empty)
//   Vol_Mec          the solid
//   Sur_Clamp_Mec    u = 0
//   Sur_Fix_x_Mec, Sur_Fix_y_Mec, Sur_Fix_z_Mec   one component = 0
//                    (axi: Sur_Fix_x_Mec is the axis, u_r = 0)
//   Sur_Imposed_Mec  vertical displacement = u_imposed[] (e.g. a rigid
//                    frictionless punch); edge coefficients 0
//   Sur_Load_Mec     normal pressure qn[] [Pa], positive = compressive,
//                    with the unit outward normal n_out[]
//   Sur_Diag_Mec     a mirror plane with normal (1, -1, 0)/sqrt 2 (3-D):
//                    u . n = 0 by a penalty Pen_Diag Y_Mec / L_Ref (GetDP
//                    constraints cannot state it; the 45-degree slices)
//   Sur_Contact_Mec  with Flag_Contact = 1: the surface that may touch a
//                    rigid plane, pressure p_c[u_vertical] with Jacobian
//                    dp_c[] (the including file defines both)
//   Sur_Out_Mec      where the displacement is printed
// and the functions qn[], n_out[], u_imposed[], p_c[], dp_c[] it uses.
//
// Loading protocols (resolutions and post-operations) live in their own
// files, which include this one: Surface_load_axi.pro (the film load on an
// axisymmetric body: operator columns and load tables) and
// Punch_contact_3d.pro (the pillar cell: a punch under load stepping with
// penalty contact).  Formulation Elasticity_Mec, PostProcessing
// Elasticity_Mec (quantities u, u_surf, q, Fz_load; 3-D also s_z, p_c, energy).

DefineConstant[
  Flag_Axi = {0, Choices{0 = "3-D", 1 = "axisymmetric"}, Name "Input/FE/0Geometry", Visible 0},
  FE_Order = {2, Choices{1 = "P1", 2 = "P2"}, Name "Input/FE/1Element order"},
  ResDir = {"", Name "Input/FE/2Output directory", Visible 0},
  Flag_Contact = {0, Choices{0 = "no contact", 1 = "penalty contact"}, Name "Input/Load/2Contact"},
  Pen_Diag = {1e6, Name "Input/FE/7Diagonal mirror penalty [Y / L_Ref]"},
  L_Ref = {1e-6, Name "Input/FE/8Penalty length [m]"}
];

N_Comp = Flag_Axi ? 2 : 3;   // displacement components
C_Vert = N_Comp - 1;         // the vertical one: y (axi) or z (3-D)

lam_c = Y_Mec * nu_Mec / ((1. + nu_Mec) * (1. - 2. * nu_Mec));
mu_c = Y_Mec / (2. * (1. + nu_Mec));
a2_c = lam_c + 2. * mu_c;

Group {
  DefineGroup[ Vol_Mec, Sur_Clamp_Mec, Sur_Fix_x_Mec, Sur_Fix_y_Mec, Sur_Fix_z_Mec, Sur_Imposed_Mec,
               Sur_Load_Mec, Sur_Diag_Mec, Sur_Contact_Mec, Sur_Out_Mec ];
  Dom_Mec = Region[ {Vol_Mec, Sur_Load_Mec, Sur_Diag_Mec, Sur_Contact_Mec, Sur_Out_Mec} ];
  Sur_Fix_Mec~{0} = Region[ Sur_Fix_x_Mec ];
  Sur_Fix_Mec~{1} = Region[ Sur_Fix_y_Mec ];
  Sur_Fix_Mec~{2} = Region[ Sur_Fix_z_Mec ];
}

Function {
  DefineFunction[ qn, n_out, u_imposed, p_c, dp_c ];
  lam[] = lam_c;
  mu[] = mu_c;
  a2[] = a2_c;
  // B_ij (rows: gradient of the test component i, columns: gradient of the
  // trial component j): B_ij[k][l] = lam d_ik d_jl + mu d_ij d_kl + mu d_il d_jk.
  // In axi the z entries meet zero gradient components and add exact zeros.
  B~{0}~{0}[] = Tensor[ a2[], 0, 0,  0, mu[], 0,  0, 0, mu[] ];
  B~{1}~{1}[] = Tensor[ mu[], 0, 0,  0, a2[], 0,  0, 0, mu[] ];
  B~{2}~{2}[] = Tensor[ mu[], 0, 0,  0, mu[], 0,  0, 0, a2[] ];
  B~{0}~{1}[] = Tensor[ 0, lam[], 0,  mu[], 0, 0,  0, 0, 0 ];
  B~{1}~{0}[] = Tensor[ 0, mu[], 0,  lam[], 0, 0,  0, 0, 0 ];
  B~{0}~{2}[] = Tensor[ 0, 0, lam[],  0, 0, 0,  mu[], 0, 0 ];
  B~{2}~{0}[] = Tensor[ 0, 0, mu[],  0, 0, 0,  lam[], 0, 0 ];
  B~{1}~{2}[] = Tensor[ 0, 0, 0,  0, 0, lam[],  0, mu[], 0 ];
  B~{2}~{1}[] = Tensor[ 0, 0, 0,  0, 0, mu[],  0, lam[], 0 ];
  // the stress row z (3-D): (s_zx, s_zy, s_zz) from the three gradients
  s_z[] = Vector[ mu[] * (CompZ[$1] + CompX[$3]), mu[] * (CompZ[$2] + CompY[$3]),
                  lam[] * (CompX[$1] + CompY[$2] + CompZ[$3]) + 2 * mu[] * CompZ[$3] ];
  k_diag[] = Pen_Diag * Y_Mec / L_Ref;
}

Constraint {
  For c In {0 : N_Comp - 1}
    { Name U_Mec~{c};
      Case {
        { Region Sur_Clamp_Mec; Value 0.; }
        { Region Sur_Fix_Mec~{c}; Value 0.; }
        If(c == C_Vert)
          { Region Sur_Imposed_Mec; Value u_imposed[]; }
        EndIf
      } }
    { Name U2_Mec~{c};   // edge (P2) coefficients: constant values constrain them to 0
      Case {
        { Region Sur_Clamp_Mec; Value 0.; }
        { Region Sur_Fix_Mec~{c}; Value 0.; }
        If(c == C_Vert)
          { Region Sur_Imposed_Mec; Value 0.; }
        EndIf
      } }
  EndFor
}

Jacobian {
  If(Flag_Axi)
    { Name Vol_Mec_J; Case { { Region All; Jacobian VolAxi; } } }
    { Name Sur_Mec_J; Case { { Region All; Jacobian SurAxi; } } }
  Else
    { Name Vol_Mec_J; Case { { Region All; Jacobian Vol; } } }
    { Name Sur_Mec_J; Case { { Region All; Jacobian Sur; } } }
  EndIf
}

Integration {
  If(Flag_Axi)
    { Name Int_Mec;
      Case { { Type Gauss;
        Case {
          { GeoElement Point; NumberOfPoints 1; }
          { GeoElement Line; NumberOfPoints 4; }      // exact for (hat in r) x P2 x r
          { GeoElement Triangle; NumberOfPoints 7; }  // hoop terms carry 1/r
          { GeoElement Quadrangle; NumberOfPoints 9; }
        } } }
    }
  Else
    { Name Int_Mec;
      Case { { Type Gauss;
        Case {
          { GeoElement Point; NumberOfPoints 1; }
          { GeoElement Line; NumberOfPoints 3; }
          { GeoElement Triangle; NumberOfPoints 6; }
          { GeoElement Tetrahedron; NumberOfPoints 4; }  // exact for P2 stiffness (degree 2)
        } } }
    }
  EndIf
}

FunctionSpace {
  For c In {0 : N_Comp - 1}
    { Name H_u~{c}; Type Form0;
      BasisFunction {
        { Name s; NameOfCoef un; Function BF_Node; Support Dom_Mec; Entity NodesOf[ All ]; }
        If(FE_Order == 2)
          { Name s2; NameOfCoef un2; Function BF_Node_2E; Support Dom_Mec; Entity EdgesOf[ All ]; }
        EndIf
      }
      Constraint {
        { NameOfCoef un; EntityType NodesOf; NameOfConstraint U_Mec~{c}; }
        If(FE_Order == 2)
          { NameOfCoef un2; EntityType EdgesOf; NameOfConstraint U2_Mec~{c}; }
        EndIf
      }
    }
  EndFor
}

Formulation {
  { Name Elasticity_Mec; Type FemEquation;
    Quantity {
      { Name ux; Type Local; NameOfSpace H_u~{0}; }
      { Name uy; Type Local; NameOfSpace H_u~{1}; }
      If(!Flag_Axi)
        { Name uz; Type Local; NameOfSpace H_u~{2}; }
      EndIf
    }
    Equation {
      // in-plane (axi) or full (3-D) stiffness, i-major
      Integral { [ B~{0}~{0}[] * Dof{d ux}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B~{0}~{1}[] * Dof{d uy}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      If(!Flag_Axi)
        Integral { [ B~{0}~{2}[] * Dof{d uz}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      EndIf
      Integral { [ B~{1}~{0}[] * Dof{d ux}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      Integral { [ B~{1}~{1}[] * Dof{d uy}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      If(!Flag_Axi)
        Integral { [ B~{1}~{2}[] * Dof{d uz}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ B~{2}~{0}[] * Dof{d ux}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ B~{2}~{1}[] * Dof{d uy}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ B~{2}~{2}[] * Dof{d uz}, {d uz} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
      EndIf
      If(Flag_Axi)
        // hoop strain u_r / r (missing from GetDP's stock axisymmetric template)
        Integral { [ Vector[lam[] / X[], 0, 0] * Dof{ux}, {d ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ Vector[lam[] / X[], 0, 0] * Dof{d ux}, {ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ a2[] / (X[] * X[]) * Dof{ux}, {ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ Vector[0, lam[] / X[], 0] * Dof{d uy}, {ux} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        Integral { [ Vector[0, lam[] / X[], 0] * Dof{ux}, {d uy} ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
        // pressure load: t = -qn n_out, weak form term -t.v
        Integral { [ qn[] * CompX[n_out[]], {ux} ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ qn[] * CompY[n_out[]], {uy} ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
      Else
        Integral { [ qn[] * CompX[n_out[]], {ux} ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ qn[] * CompY[n_out[]], {uy} ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ qn[] * CompZ[n_out[]], {uz} ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        // the diagonal mirror: k (u . n)(v . n), n = (1, -1, 0)/sqrt 2
        Integral { [ 0.5 * k_diag[] * Dof{ux}, {ux} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ -0.5 * k_diag[] * Dof{uy}, {ux} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ -0.5 * k_diag[] * Dof{ux}, {uy} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        Integral { [ 0.5 * k_diag[] * Dof{uy}, {uy} ]; In Sur_Diag_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        If(Flag_Contact)
          // the rigid plane pushes with p_c: residual term + int p_c v_z, and its Jacobian
          Integral { [ p_c[{uz}], {uz} ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
          Integral { JacNL[ dp_c[{uz}] * Dof{uz}, {uz} ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; }
        EndIf
      EndIf
    }
  }
}

PostProcessing {
  { Name Elasticity_Mec; NameOfFormulation Elasticity_Mec;
    Quantity {
      If(Flag_Axi)
        { Name u; Value { Term { [ Vector[{ux}, {uy}, 0] ]; In Dom_Mec; Jacobian Vol_Mec_J; } } }
        { Name u_surf; Value { Term { [ Vector[{ux}, {uy}, 0] ]; In Sur_Out_Mec; Jacobian Sur_Mec_J; } } }
        { Name q; Value { Term { [ qn[] ]; In Sur_Load_Mec; Jacobian Sur_Mec_J; } } }
        // axial force of the load per radian: int qn n_z r ds  [N/rad]
        { Name Fz_load; Value { Integral { [ qn[] * CompY[n_out[]] ];
            In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; } } }
      Else
        { Name u; Value { Term { [ Vector[{ux}, {uy}, {uz}] ]; In Dom_Mec; Jacobian Vol_Mec_J; } } }
        { Name u_surf; Value { Term { [ Vector[{ux}, {uy}, {uz}] ]; In Sur_Out_Mec; Jacobian Sur_Mec_J; } } }
        // vertical force of the load: int qn n_z ds  [N]
        { Name Fz_load; Value { Integral { [ qn[] * CompZ[n_out[]] ];
            In Sur_Load_Mec; Jacobian Sur_Mec_J; Integration Int_Mec; } } }
        { Name s_z; Value { Term { [ s_z[ {d ux}, {d uy}, {d uz} ] ]; In Vol_Mec; Jacobian Vol_Mec_J; } } }
        { Name p_c; Value { Term { [ p_c[ {uz} ] ]; In Sur_Contact_Mec; Jacobian Sur_Mec_J; } } }
        // strain energy 1/2 int eps : C : eps = 1/2 sum_ij grad u_i . B_ij grad u_j  [J]
        { Name energy; Value {
            Integral { [ 0.5 * {d ux} * (B~{0}~{0}[] * {d ux}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d ux} * (B~{0}~{1}[] * {d uy}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d ux} * (B~{0}~{2}[] * {d uz}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uy} * (B~{1}~{0}[] * {d ux}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uy} * (B~{1}~{1}[] * {d uy}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uy} * (B~{1}~{2}[] * {d uz}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uz} * (B~{2}~{0}[] * {d ux}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uz} * (B~{2}~{1}[] * {d uy}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
            Integral { [ 0.5 * {d uz} * (B~{2}~{2}[] * {d uz}) ]; In Vol_Mec; Jacobian Vol_Mec_J; Integration Int_Mec; }
          } }
      EndIf
    }
  }
}
