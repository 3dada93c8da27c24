// electroadhesion_data.pro -- what geo/electrode.geo and
// pro/electroadhesion.pro share (the ONELAB pairing): the physical-group
// tags.  Tag numbers live here only; the .geo gives each group its name
// ("Lens_Sur", ...) and the C layer finds groups by those names.
//
//   volumes   CERAMIC, ELASTOMER, PILLARS (the effective pillar layer), LENS, AIR
//   surfaces  EL_POS (electrodes k odd, +V0/2), EL_NEG (k even, -V0/2),
//             ANTISYM (the antisymmetry plane x = 0, V = 0),
//             LENS_SUR (the lens towards the air: the body of the force)

CERAMIC = 1; ELASTOMER = 2; PILLARS = 3; LENS = 4; AIR = 5;
EL_POS = 11; EL_NEG = 12; ANTISYM = 13; LENS_SUR = 14;
