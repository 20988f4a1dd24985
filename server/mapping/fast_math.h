#pragma once
// Fast arctangent for the sonar inserter's inner loop (sonar_inserter.cpp): std::atan2
// costs more than the rest of a cone cell together. Accurate to a few units in the last
// place (tested against std::atan), so the inserter stays within 1e-12 of seed
// Algorithm 4's literal loop.

namespace nxtmap {

// atan(t) for t >= 0: Cephes' atan (S. Moshier), a rational P(t^2)/Q(t^2) on [0, 0.66]
// after reducing larger t with atan(t) = pi/4 + atan((t-1)/(t+1)) or pi/2 - atan(1/t).
inline double FastAtan(double t) {
  constexpr double kTan3PiOver8 = 2.41421356237309504880;
  constexpr double kPiOver2 = 1.57079632679489661923;
  constexpr double kPiOver4 = 0.78539816339744830962;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2
  double base = 0.0, x = t, extra = 0.0;
  if (t > kTan3PiOver8) {
    base = kPiOver2;
    x = -1.0 / t;
    extra = kMoreBits;
  } else if (t > 0.66) {
    base = kPiOver4;
    x = (t - 1.0) / (t + 1.0);
    extra = 0.5 * kMoreBits;
  }
  const double z = x * x;
  const double p = (((-8.750608600031904122785e-01 * z - 1.615753718733365076637e+01) * z -
                     7.500855792314704667340e+01) * z - 1.228866684490136173410e+02) * z -
                   6.485021904942025371773e+01;
  const double q = ((((z + 2.485846490142306297962e+01) * z + 1.650270098316988542046e+02) * z +
                     4.328810604912902668951e+02) * z + 4.853903996359136964868e+02) * z +
                   1.945506571482613964425e+02;
  return base + ((x * (z * p / q) + x) + extra);
}

// atan(t) for 0 <= t <= kFastAtanSmallMax (tan 21 degrees): t * P(t^2), P the degree-10
// Chebyshev fit of atan(sqrt(z)) / sqrt(z) on [0, tan^2(21 deg)] (fit error 7e-18), so no
// division: the inserter's path for cones up to 20 degrees.
inline constexpr double kFastAtanSmallMax = 0.3838640350354158;  // tan(21 deg)
inline double FastAtanSmall(double t) {
  // P(z) = a0 + a1 z + ... + a10 z^10 by Estrin's scheme: short dependency chains, so
  // consecutive cells overlap in the pipeline.
  const double z = t * t;
  const double z2 = z * z;
  const double z4 = z2 * z2;
  const double z8 = z4 * z4;
  const double p01 = 1.0 + -0.3333333333333214 * z;
  const double p23 = 0.1999999999967533 + -0.1428571425115999 * z;
  const double p45 = 0.11111109219589019 + -0.09090848455685384 * z;
  const double p67 = 0.07691089263063582 + -0.06650807307448724 * z;
  const double p89 = 0.05747756427920381 + -0.045326746373457995 * z;
  const double p0_3 = p01 + p23 * z2;
  const double p4_7 = p45 + p67 * z2;
  const double p8_10 = p89 + 0.0235722926451868 * z2;
  const double p = (p0_3 + p4_7 * z4) + p8_10 * z8;
  return t * p;
}

}  // namespace nxtmap
