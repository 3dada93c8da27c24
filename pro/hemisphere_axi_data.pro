// hemisphere_axi_data.pro -- what geo/hemisphere_axi.geo and
// pro/hemisphere_axi.pro share (the ONELAB pairing): the lens radius and the
// physical-group tags.  Tag numbers live here only; the .geo gives each group
// its name ("Sur_Film", ...) and the C layer finds groups by those names.
//
//   VOL_MEC  the solid                 SUR_FILM  the arc (the film presses here)
//   SUR_BASE the base plane z = 0      SUR_AXIS  the axis r = 0
//   PNT_APEX the apex

DefineConstant[
  R_L = {1.7e-3, Name "Input/Geometry/1Lens radius [m]"}
];

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; PNT_APEX = 21;
