// substrate_axi_data.pro -- what geo/substrate_axi.geo and
// pro/substrate_axi.pro share (the ONELAB pairing): the physical-group tags.
// Tag numbers live here only; the .geo gives each group its name
// ("Sur_Film", ...) and the C layer finds groups by those names.
//
//   VOL_MEC  the layer                 SUR_FILM  the top z = 0 (the film side)
//   SUR_BASE the bottom, on the support SUR_AXIS the axis r = 0
//   SUR_SIDE the side r = R_sub (free)

VOL_MEC = 1; SUR_FILM = 11; SUR_BASE = 12; SUR_AXIS = 13; SUR_SIDE = 14;
