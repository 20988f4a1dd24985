#pragma once
// Helpers for the config sections read at the edge (common/config.h): validators that
// refuse NaN and infinity (a YAML `.inf` is a number), degrees in a file read as radians,
// and number texts that read back exactly, for writing the effective config (a session
// log's record must give back the very options it ran on).

#include <string>

#include "common/config.h"

namespace nxtmap {

// Refuses a non-finite value, then applies `also` (when given).
Validator<double> FiniteValue(Validator<double> also = {});
Validator<double> PositiveFinite();
Validator<double> NonNegativeFinite();
// lo < v < hi (open) or lo <= v <= hi (closed) on each side as asked; finite.
Validator<double> FiniteBetween(double lo, bool lo_closed, double hi, bool hi_closed);

// `key` in degrees (checked by `check_deg`), returned in radians; an absent key keeps
// `fallback_rad` exactly.
double GetDegreesAsRadians(const ConfigReader& r, const std::string& key, double fallback_rad,
                           const Validator<double>& check_deg);

// The shortest text that reads back as exactly `v`.
std::string NumberText(double v);

// `rad` in degrees, written so that DegToRad of the text gives back exactly `rad`: the
// fewest decimals that do (the default 20 degrees is "20", not "20.000000000000004"), else
// the shortest form of a double within a few ulps of RadToDeg(rad) that does. Any angle
// read from a file (a DegToRad value) has such a text; others come back to 1 ulp.
std::string DegreesText(double rad);

}  // namespace nxtmap
