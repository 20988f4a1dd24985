#pragma once
// Unit constants. Inside the code everything is SI (m, rad, s); these name the
// conversions at the edges (wire formats, config files in degrees or cm).

namespace nxtmap::units {

inline constexpr double kMetresPerMillimetre = 0.001;
inline constexpr double kMetresPerCentimetre = 0.01;
inline constexpr double kMillimetresPerMetre = 1000.0;
inline constexpr double kCentimetresPerMetre = 100.0;
inline constexpr double kDegreesPerDecidegree = 0.1;

}  // namespace nxtmap::units
