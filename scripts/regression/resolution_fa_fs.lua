-- fa = / fs =: OpenSCAD's segment rule, here fs decides (small circle).
return cylinder{h = 3, r = 4, fa = 6, fs = 1}
