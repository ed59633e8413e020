"""Dynamic flooding of damaged ships (Vredeveldt & Journee 1993 ch. 4-6 and app. B; Trincas,
"Safety for damaged vessels as probability of non-capsizing in following seas", for sloshing).

Modules, one concern each:
  compartments  exact volume / level / centre of the water for any heel, trim and volume
  openings      damage orifices, cross ducts, vents: Bernoulli flow in horizontal strips
  air           air state (isothermal / isentropic / atmospheric) and compressible nozzle flow
  model         the flooding ODE (water volumes, air masses, volume through each opening)
  sloshing      floodwater as MuJoCo bodies: rigid part + pendulum tuned to the lowest mode
  definition    the ship file's [[compartments]] / [[openings]] -> FloodingDefinition
  residual      residual GZ with frozen floodwater (Vredeveldt & Journee 1993, Fig. 6.3)
  analysis      Table 6.2 characteristics (max heel, time to zero heel, area)

The force model is the `flooding` plugin (mjship.plugins.flooding); ``mjship residual-gz
RECORD.nc --times ...`` draws the residual stability curves of a run. Theory:
docs/theory/flooding.md and docs/theory/sloshing.md.
"""
