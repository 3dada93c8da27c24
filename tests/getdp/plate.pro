// plate.pro -- binds tests/getdp/plate.geo to pro/lib/Electrostatics.pro.
DefineConstant[ epsr_d = {3., Name "Input/Material/1Slab permittivity"} ];
Group {
  Vol_Ele = Region[ 1 ];
  Sur_V0_Ele = Region[ 11 ];
  Sur_Vp_Ele = Region[ 12 ];
  Vol_Skin_Ele = ElementsOf[ Vol_Ele, OnOneSideOf Sur_Vp_Ele ];
}
Function { epsr[] = epsr_d; }
Include "../../pro/lib/Electrostatics.pro";
