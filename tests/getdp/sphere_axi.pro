// sphere_axi.pro -- binds tests/getdp/sphere_axi.geo to pro/lib/Electrostatics.pro
// (axisymmetric, vacuum).
Group {
  Vol_Ele = Region[ 1 ];
  Sur_V0_Ele = Region[ 11 ];
  Sur_Vp_Ele = Region[ 12 ];
  Vol_Skin_Ele = ElementsOf[ Vol_Ele, OnOneSideOf Sur_Vp_Ele ];
}
Function { epsr[] = 1.; }
Include "../../pro/lib/Electrostatics.pro";
