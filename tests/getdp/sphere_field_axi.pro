// sphere_field_axi.pro -- binds tests/getdp/sphere_field_axi.geo to
// pro/lib/Electrostatics.pro: steady conduction (model 1), a sphere of bulk
// conductivity sig_i and surface conductivity sig_s (Eq. 5.4) in a medium of
// conductivity sig_o, axisymmetric.  PostOperation Probe prints the
// potential on the axis at z = +-rho1 and +-rho2 (outside the sphere).
DefineConstant[
  sig_o = {1., Name "Input/Materials/1Outer conductivity [S/m]"},
  sig_i = {0.01, Name "Input/Materials/2Sphere conductivity [S/m]"},
  sig_s = {0., Name "Input/Materials/3Sphere surface conductivity [S]"},
  rho1 = {1.5e-3, Name "Input/Probe/1First radius [m]"},
  rho2 = {3e-3, Name "Input/Probe/2Second radius [m]"}
];
Group {
  Outer = Region[ 1 ];
  Sphere = Region[ 2 ];
  Vol_Ele = Region[ {Outer, Sphere} ];
  Sur_V0_Ele = Region[ 11 ];
  Sur_Vp_Ele = Region[ 12 ];
  Sur_S_Ele = Region[ 14 ];
  Vol_Skin_Ele = ElementsOf[ Outer, OnOneSideOf Sur_S_Ele ];
}
Function {
  epsr[] = 1.;
  sigma[ Outer ] = sig_o;
  sigma[ Sphere ] = sig_i;
  sigma_s[] = sig_s;
}
Include "../../pro/lib/Electrostatics.pro";
PostOperation {
  { Name Probe; NameOfPostProcessing Ele_Post;
    Operation {
      Print[ v, OnPoint {0, rho1, 0}, Format Table, File StrCat[ ResDir, "probe.txt" ] ];
      Print[ v, OnPoint {0, -rho1, 0}, Format Table, File > StrCat[ ResDir, "probe.txt" ] ];
      Print[ v, OnPoint {0, rho2, 0}, Format Table, File > StrCat[ ResDir, "probe.txt" ] ];
      Print[ v, OnPoint {0, -rho2, 0}, Format Table, File > StrCat[ ResDir, "probe.txt" ] ];
    }
  }
}
