// Fast arctangent and logarithm over lanes of doubles (simd_lanes.h), for the sonar
// inserter's inner loops: std::atan2 and std::log cost more than the rest of a cone cell
// together. Accurate to a few units in the last place (fast_math_test.cpp), so the
// inserter's float cells stay equal to those of seed Algorithm 4's literal loop.
//
// No include guard: included once for each lane type, inside a namespace that names it
// `Lanes` (fast_math.h for one lane, sonar_inserter.cpp for each SimdLevel).

// (a + c) * z: a step of Horner's scheme. (A function, not a lambda: a lambda would not be
// compiled for the includer's target.)
inline Lanes::D MulAdd(Lanes::D a, double c, Lanes::D z) {
  return Lanes::Mul(Lanes::Add(a, Lanes::Splat(c)), z);
}

// atan2(y, x) in [-pi, pi] for max(|x|, |y|) > 0 (the caller handles (0, 0) and NaN: the
// result there is unspecified): Cephes' atan (S. Moshier), a rational P(t^2)/Q(t^2) on
// [0, 0.66], of t = min(|x|, |y|) / max(|x|, |y|) in [0, 1] (t > 0.66 reduced by
// atan(t) = pi/4 + atan((t - 1)/(t + 1))), then the octant's symmetries as selects.
inline Lanes::D Atan2Lanes(Lanes::D y, Lanes::D x) {
  using L = Lanes;
  constexpr double kPiOver2 = kPi / 2.0;
  constexpr double kPiOver4 = kPi / 4.0;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // pi/2 - kPiOver2
  const L::D ax = L::Abs(x), ay = L::Abs(y);
  const L::M y_larger = L::Lt(ax, ay);
  const L::D n = L::Select(y_larger, ax, ay), m = L::Select(y_larger, ay, ax);
  const L::M reduce = L::Gt(n, L::Mul(L::Splat(0.66), m));
  const L::D u = L::Div(L::Select(reduce, L::Sub(n, m), n), L::Select(reduce, L::Add(n, m), m));
  const L::D z = L::Mul(u, u);
  // p = ((((c0 z + c1) z + c2) z + c3) z + c4), q = (((((z + d0) z + d1) z + d2) z + d3) z + d4)
  const L::D p = L::Add(
      MulAdd(MulAdd(MulAdd(L::Mul(L::Splat(-8.750608600031904122785e-01), z),
                              -1.615753718733365076637e+01, z),
                      -7.500855792314704667340e+01, z),
              -1.228866684490136173410e+02, z),
      L::Splat(-6.485021904942025371773e+01));
  const L::D q = L::Add(
      MulAdd(MulAdd(MulAdd(MulAdd(z, 2.485846490142306297962e+01, z),
                              1.650270098316988542046e+02, z),
                      4.328810604912902668951e+02, z),
              4.853903996359136964868e+02, z),
      L::Splat(1.945506571482613964425e+02));
  const L::D zero = L::Splat(0.0);
  L::D a = L::Add(L::Select(reduce, L::Splat(kPiOver4), zero),
                  L::Add(L::Add(L::Mul(u, L::Div(L::Mul(z, p), q)), u),
                         L::Select(reduce, L::Splat(0.5 * kMoreBits), zero)));
  a = L::Select(L::Gt(ay, ax), L::Add(L::Sub(L::Splat(kPiOver2), a), L::Splat(kMoreBits)), a);
  a = L::Select(L::Lt(x, zero), L::Sub(L::Splat(kPi), a), a);
  return L::Select(L::Lt(y, zero), L::Neg(a), a);
}

// log(x) for positive normal finite x, within a few units of 1e-16 of std::log:
// x = 2^e * m, m in [1, 2), c = 1 + i / kLogTableSize the table point nearest m,
// log(x) = e log 2 + log(c) + log1p(m / c - 1) with |m / c - 1| <= 1/256, log1p by its
// series to r^6 (the rest is below 3e-18). log(1) is exactly 0 (c = 1, r = 0).
// `inv_c` and `log_c` hold 1 / c and log(1 / (1 / c)) for i in [0, kLogTableSize]
// (FastLog builds them); any input indexes within them.
inline constexpr int kLogTableBits = 7;
inline constexpr int kLogTableSize = 1 << kLogTableBits;
inline Lanes::D LogLanes(Lanes::D x, const double* inv_c, const double* log_c) {
  using L = Lanes;
  constexpr std::uint64_t kMantissa = (std::uint64_t{1} << 52) - 1;
  constexpr std::uint64_t kOneExponent = std::uint64_t{1023} << 52;
  constexpr double kLn2Hi = 6.93147180369123816490e-01;  // e * kLn2Hi is exact for |e| < 2048
  constexpr double kLn2Lo = 1.90821492927058770002e-10;  // ln 2 - kLn2Hi
  // 2^52 + 2^51: adding a small integer's bits to its bits gives that integer plus it.
  constexpr std::uint64_t kMagicBits = 0x4338000000000000;
  constexpr double kMagic = 6755399441055744.0;
  const L::U bits = L::Bits(x);
  // e = biased exponent - 1023, as a double (exactly: both are small integers).
  const L::D ed = L::Sub(L::Sub(L::FromBits(L::AddU(L::ShiftRight<52>(bits), L::SplatU(kMagicBits))),
                                L::Splat(kMagic)),
                         L::Splat(1023.0));
  // Round (m - 1) * kLogTableSize to the nearest i by the top kLogTableBits + 1 bits of m.
  const L::U i = L::ShiftRight<1>(L::AddU(
      L::AndU(L::ShiftRight<52 - kLogTableBits - 1>(bits), L::SplatU(2 * kLogTableSize - 1)),
      L::SplatU(1)));
  const L::D m = L::FromBits(L::OrU(L::AndU(bits, L::SplatU(kMantissa)), L::SplatU(kOneExponent)));
  const L::D r = L::Sub(L::Mul(m, L::Gather(inv_c, i)), L::Splat(1.0));
  const L::D r2 = L::Mul(r, r);
  // log1p(r) = r - r^2/2 + r^3/3 - r^4/4 + r^5/5 - r^6/6, paired for short chains.
  const L::D p = L::Mul(
      r2, L::Add(L::Add(L::Splat(-0.5), L::Mul(r, L::Splat(1.0 / 3.0))),
                 L::Mul(r2, L::Add(L::Add(L::Splat(-0.25), L::Mul(r, L::Splat(0.2))),
                                   L::Mul(r2, L::Splat(-1.0 / 6.0))))));
  return L::Add(L::Add(L::Mul(ed, L::Splat(kLn2Hi)), L::Gather(log_c, i)),
                L::Add(r, L::Add(p, L::Mul(ed, L::Splat(kLn2Lo)))));
}
