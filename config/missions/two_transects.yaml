# The paper's mission: two transects filmed along the sea floor, starting and
# ending at the home point, with the support boat nearby.
name: two_transects
waypoints:            # name: [x east, y north, z depth] in metres
  home: [0.0, 0.0, 0.0]
  boat: [20.0, -15.0, 0.0]
  t1_start: [60.0, 20.0, 0.0]
  t1_end: [60.0, 80.0, 0.0]
  t2_start: [100.0, 20.0, 0.0]
  t2_end: [100.0, 80.0, 0.0]
transects:            # in mission order: [start, end]
  - [t1_start, t1_end]
  - [t2_start, t2_end]
