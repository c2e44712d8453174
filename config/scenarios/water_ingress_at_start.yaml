# Scenario for the simulated AUV (auv_sim_node, param ~scenario); format in
# config/scenarios/water_ingress.yaml.
description: Water ingress detected 20 s after the start, at home at the surface.
faults:
  - at: 20
    fault: water_ingress
