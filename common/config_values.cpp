#include "common/config_values.h"

#include <charconv>
#include <cmath>
#include <sstream>

#include "common/angle.h"

namespace nxtmap {

Validator<double> FiniteValue(Validator<double> also) {
  return [also](const double& v) {
    if (!std::isfinite(v)) return std::string("must be a finite number");
    return also ? also(v) : std::string{};
  };
}

Validator<double> PositiveFinite() { return FiniteValue(Positive<double>()); }

Validator<double> NonNegativeFinite() { return FiniteValue(NonNegative<double>()); }

Validator<double> FiniteBetween(double lo, bool lo_closed, double hi, bool hi_closed) {
  return FiniteValue([=](const double& v) {
    const bool ok = (lo_closed ? v >= lo : v > lo) && (hi_closed ? v <= hi : v < hi);
    if (ok) return std::string{};
    std::ostringstream s;
    s << "must be in " << (lo_closed ? "[" : "(") << lo << ", " << hi << (hi_closed ? "]" : ")");
    return s.str();
  });
}

double GetDegreesAsRadians(const ConfigReader& r, const std::string& key, double fallback_rad,
                           const Validator<double>& check_deg) {
  if (!r.Has(key)) return fallback_rad;
  return DegToRad(r.Require<double>(key, check_deg));
}

std::string NumberText(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

std::string DegreesText(double rad) {
  const double deg = RadToDeg(rad);
  char buf[64];
  for (int decimals = 0; decimals <= 17; ++decimals) {
    const auto res = std::to_chars(buf, buf + sizeof buf, deg, std::chars_format::fixed, decimals);
    double back = 0.0;
    std::from_chars(buf, res.ptr, back);
    if (DegToRad(back) == rad) return std::string(buf, res.ptr);
  }
  constexpr int kUlps = 8;
  double up = deg, down = deg;
  for (int i = 0; i < kUlps; ++i) {
    up = std::nextafter(up, HUGE_VAL);
    down = std::nextafter(down, -HUGE_VAL);
    if (DegToRad(up) == rad) return NumberText(up);
    if (DegToRad(down) == rad) return NumberText(down);
  }
  return NumberText(deg);
}

}  // namespace nxtmap
