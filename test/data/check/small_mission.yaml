# The mission of small_contract.yaml: one waypoint, no transect.
name: small
waypoints:
  home: [0.0, 0.0, 0.0]
transects: []
