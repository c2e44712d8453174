// Parameters of the simulated AUV (config/auv_sim.yaml documents each one).
#ifndef NMR_DELIBERATION_SIM_VEHICLE_CONFIG_H_
#define NMR_DELIBERATION_SIM_VEHICLE_CONFIG_H_

#include <string>

#include "nmr_deliberation/common/expected.h"

namespace nmr_deliberation::sim {

struct VehicleConfig {
  // Kinematics.
  double cruise_speed = 1.5;     // m/s, horizontal speed of move_to, go_*
  double transect_speed = 1.0;   // m/s, horizontal speed along a transect
  double dive_rate = 0.5;        // m/s, descent speed of dive
  double surface_rate = 0.5;     // m/s, ascent speed of surface and go_*
  double float_rate = 0.2;       // m/s, passive ascent without propulsion
  double survey_depth = 5.0;     // m, depth reached by dive
  double surface_depth = 0.1;    // m, shallower (and not moving) is surface
  double place_tolerance = 1.0;  // m, horizontal radius of a waypoint
  // Localisation.
  double usbl_min_depth = 0.5;      // m, the USBL transponder needs this depth
  double usbl_range = 200.0;        // m, USBL reaches this far from the boat
  double gps_precision = 1.0;       // m, precision right after a GPS fix
  double usbl_precision = 3.0;      // m, precision while the USBL is captured
  double precision_growth = 0.3;    // m/s, error growth without any fix
  double initial_precision = 50.0;  // m, before the first fix
  double localization_threshold = 10.0;  // m, precise below, imprecise at/above
  // Energy.
  double battery_initial = 100.0;         // %, charge at start
  double drain_per_metre = 0.05;          // %/m travelled (3-D) while moving
  double drain_per_second = 0.02;         // %/s while not moving
  double camera_drain_per_second = 0.01;  // %/s extra while the camera is on
  // Skills.
  double camera_switch_time = 1.0;  // s, camera_on / camera_off duration
};

// Reads a vehicle file; every field must be present, positive, and no other
// key may appear. Errors name the file, line and field.
Expected<VehicleConfig> ParseVehicleConfig(const std::string& text,
                                           const std::string& source);
Expected<VehicleConfig> LoadVehicleConfig(const std::string& path);

}  // namespace nmr_deliberation::sim

#endif  // NMR_DELIBERATION_SIM_VEHICLE_CONFIG_H_
