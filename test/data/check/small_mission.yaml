# The mission of small_contract.yaml: the home point and the support boat
# (every mission has one), no transect.
name: small
waypoints:
  home: [0.0, 0.0, 0.0]
  boat: [20.0, -15.0, 0.0]
transects: []
