# Seed Figure 8 (hertz contacts): mu_min over A for the seed's two F_P, 0.1 and 0.001 (caption of
# seed Figure 8; docs/model.md, Figures, item 8). The seed gives no A or f grid: A spans 1e-4 to 1 (4 per
# decade), so that both curves run from the plateau mu_min = 1 down to mu_min < 0.1.
# Run: vibro twoblock workflow/config/twoblock/fig8_hertz.yaml --mu-min --out fig8_hertz.csv
model: {kind: two_block, beta: 1.5, spring: compression, k1: 1, k2: 1, gamma: 5, l0: 1, mass: 1}
drive:
  A: {min: 1.0e-4, max: 1.0, n: 17, log: true}
  F_P: [0.1, 0.001]
# The minimum sits at a resonance dip of the top plate (f ~ 0.05-0.3 here); a log grid in f
# (15 per decade, no minimum on its edges) resolves it, then a Brent search refines it where the
# motion is periodic.
sweep:
  f: {min: 0.005, max: 5.0, n: 46, log: true}
transient_periods: 40
measure_periods: 40
tolerance: 1.0e-8
irregular_periods: 200
