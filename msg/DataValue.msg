# One datum of the skill layer: a name and one or more numbers.
# Scalars have one value (battery: percent, localization_precision: metres);
# position has three (x east, y north, z depth below the surface; metres).
string name
float64[] values
