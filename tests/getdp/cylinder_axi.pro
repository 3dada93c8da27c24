// cylinder_axi.pro -- uniaxial patch test of pro/lib/Elasticity.pro
// (Flag_Axi = 1, through the loading protocol pro/lib/Surface_load_axi.pro
// with the model's own load, Load_Mode = 2).
// A hollow cylinder under a uniform axial tension sigma on its top, rollers
// (u_z = 0) at the bottom, traction-free sides.  Exact solution, linear in
// (r, z), reproduced by P1 and P2 elements to round-off:
//   u_z = sigma z / Y,   u_r = -nu sigma r / Y.
// Run:
//   gmsh tests/getdp/cylinder_axi.geo -2 -format msh22 -o cylinder_axi.msh
//   getdp tests/getdp/cylinder_axi.pro -msh cylinder_axi.msh -solve Elasticity_axi
DefineConstant[
  Y = {1.365e6, Name "Input/Material/1Young's modulus [Pa]"},
  nu = {0.49, Name "Input/Material/2Poisson's ratio [-]"},
  sigma = {1e3, Name "Input/Load/1Axial tension [Pa]"}
];
Group {
  Vol_Mec = Region[ 1 ];
  Sur_Load_Mec = Region[ 11 ];
  Sur_Fix_y_Mec = Region[ 12 ];   // u_z = 0 (axi: y is the axial coordinate)
  Sur_Out_Mec = Region[ {11, 12, 13} ];
}
Y_Mec = Y; nu_Mec = nu;
Function {
  // outward normal of the top z = L is +z
  n_out[] = Normal[] * ((CompY[Normal[]] >= 0.) ? 1. : -1.);
  qn[] = -sigma; // a tension is a negative pressure
}
Load_Mode = 2;
Include "../../pro/lib/Surface_load_axi.pro";
