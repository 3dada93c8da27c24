// pillar_cell_data.pro -- what geo/pillar_cell.geo and pro/pillar_cell.pro
// share (the ONELAB pairing): the physical-group tags.  Tag numbers live here
// only; the .geo gives each group its name ("Foot", ...) and the C layer
// finds groups by those names.
//
//   ELASTOMER  the layer (volume)
//   FOOT       the pillar-top footprint z = 0, r < r_p
//   FREE       the free surface z = 0, r > r_p
//   SUPPORT    the support z = -H
//   YMIR, XMIR the mirror planes y = 0 and x = d_p/2
//   DIAG       the mirror plane y = x (the diagonal)

ELASTOMER = 1; FOOT = 11; FREE = 12; SUPPORT = 13; YMIR = 14; XMIR = 15; DIAG = 16;
