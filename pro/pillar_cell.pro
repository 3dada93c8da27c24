// pillar_cell.pro -- one eighth of a pillar-array unit cell (geo/pillar_cell.geo)
// bound to the template lib/Elasticity.pro through the loading protocol
// lib/Punch_contact_3d.pro (thesis section 4.3.2); tags from
// pillar_cell_data.pro, shared with the .geo.
//
// The rigid pillar tops push the elastomer down: u_z = -delta on the
// footprint r < r_p, without shear (frictionless).  u = 0 on the support
// z = -H; zero normal displacement on the mirror planes y = 0, x = d_p/2
// and y = x.  Model 1: the rest of the surface is traction free.  Model 2
// (Flag_Contact = 1): the base plane between the pillars, h_p above the
// pillar tops, is rigid and frictionless, with the penalty pressure of
// Eq. 4.5, p = C_f w^(3/2).
//
// Alone, its defaults push the pillar 1 um into a 140 um layer (d_p = 14
// um, model 1) in one step and show u (PostOperation Fields_3d);
// energy.txt holds the cell's strain energy W, so the punch force of the
// whole pillar is 8 (2 W / Delta) (tests/test_formulations.c compares it
// with the C layer's F_p_N).  The C layer passes the case's values
// (csrc/models/pillar/pillar.c).
// Run:
//   gmsh geo/pillar_cell.geo -3 -format msh22 -o pillar_cell.msh
//   getdp pro/pillar_cell.pro -msh pillar_cell.msh -solve Elasticity_3d -pos Fields_3d -petsc_prealloc 400
DefineConstant[
  Y = {1.365e6, Name "Input/Material/1Young's modulus [Pa]"},
  nu = {0.499, Name "Input/Material/2Poisson's ratio"}
];

Include "pillar_cell_data.pro";

Group {
  Vol_Mec = Region[ ELASTOMER ];
  Foot = Region[ FOOT ]; Free = Region[ FREE ];
  Sur_Fix_x_Mec = Region[ {SUPPORT, XMIR} ];
  Sur_Fix_y_Mec = Region[ {SUPPORT, YMIR} ];
  Sur_Fix_z_Mec = Region[ SUPPORT ];
  Sur_Imposed_Mec = Region[ FOOT ];   // the punch
  Sur_Diag_Mec = Region[ DIAG ];
  Sur_Contact_Mec = Region[ FREE ];
  Sur_Out_Mec = Region[ {FOOT, FREE} ];
  Vol_Skin_Mec = ElementsOf[ Vol_Mec, OnOneSideOf Foot ];
}

Y_Mec = Y; nu_Mec = nu;

Include "lib/Punch_contact_3d.pro";
