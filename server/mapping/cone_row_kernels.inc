// The two inner loops of the sonar inserter (sonar_inserter.cpp) over lanes of doubles
// (simd_lanes.h): the geometry of a row of cells as seen from the sensor, and one
// reading's update of a stretch of that row (seed Algorithm 4, lines 5-15; eq. 3.3).
// Each lane does exactly the scalar operations of perception_model.h's functions, so every
// SimdLevel gives the same cells.
//
// No include guard: included once for each lane type, after fast_math_lanes.inc, inside a
// namespace that names it `Lanes` and sees the structs ConeConstants, ConeAxis and RowStretch
// (sonar_inserter.cpp).

// For `count` cells of a row, the first at column `first_x`, `dy` (cell centre y - sensor
// y) above the sensor at x = `apex_x`: distance[i] = sqrt(dx^2 + dy^2), bearing[i] =
// atan2(dy, dx) (Atan2Lanes: the caller fixes a cell whose centre is the sensor's), and
// by_distance[i] = eq. 3.3's distance term 0.5 + (R - distance) / R / 4. The arrays hold
// `count` rounded up to Lanes::kWidth.
inline void RowGeometry(double origin_x, double resolution_m, int first_x, int count, double apex_x,
                        double dy, double range_m, double inv_range, double* distance,
                        double* bearing, double* by_distance) {
  using L = Lanes;
  const L::D dy_v = L::Splat(dy), dy_sq = L::Splat(dy * dy);
  for (int i = 0; i < count; i += L::kWidth) {
    // GridGeometry::CellCentre: origin + (x + 0.5) * resolution.
    const L::D column = L::Add(L::Splat(static_cast<double>(first_x + i)), L::Iota());
    const L::D centre_x =
        L::Add(L::Splat(origin_x), L::Mul(L::Add(column, L::Splat(0.5)), L::Splat(resolution_m)));
    const L::D dx = L::Sub(centre_x, L::Splat(apex_x));
    const L::D d = L::Sqrt(L::Add(L::Mul(dx, dx), dy_sq));
    L::Store(distance + i, d);
    L::Store(bearing + i, Atan2Lanes(dy_v, dx));
    L::Store(by_distance + i,
             L::Add(L::Splat(0.5), L::Mul(L::Mul(L::Sub(L::Splat(range_m), d), L::Splat(inv_range)),
                                          L::Splat(0.25))));
  }
}

// Seed Algorithm 4, lines 5-15, for each reading `axes[k]` in turn over its stretch of the
// row, cells stretches[k].first..last (inclusive): a cell within the cone
// (ClassifyConePoint) gets L += +/-log(s / (1 - s)), s = ConeCertainty, clamped to +/-bound
// (OccupancyGrid::AddToCell); the others keep their value bit for bit.
inline void ApplyReadingsToRow(const ConeConstants& cone, const ConeAxis* axes,
                               const RowStretch* stretches, int readings, const double* distance,
                               const double* bearing, const double* by_distance, float* values,
                               double bound) {
  using L = Lanes;
  const L::D beta = L::Splat(cone.half_angle_rad), inv_beta = L::Splat(cone.inv_half_angle);
  const L::D p_max = L::Splat(cone.p_max), bound_v = L::Splat(bound), minus_bound = L::Splat(-bound);
  const L::D pi = L::Splat(kPi), minus_pi = L::Splat(-kPi), two_pi = L::Splat(2.0 * kPi);
  const L::D half = L::Splat(0.5), quarter = L::Splat(0.25), one = L::Splat(1.0);
  for (int k = 0; k < readings; ++k) {
    const L::D theta = L::Splat(axes[k].theta);
    const L::D surface = L::Splat(axes[k].surface_m), free = L::Splat(axes[k].free_m);
    const int last = stretches[k].last;
    const L::D last_v = L::Splat(static_cast<double>(last));
    // Unaligned blocks from the first cell; lanes past the last are masked out (the arrays
    // have room for a whole block past it).
    for (int i = stretches[k].first; i <= last; i += L::kWidth) {
      const L::D index = L::Add(L::Splat(static_cast<double>(i)), L::Iota());
      const L::D d = L::Load(distance + i);
      // |NormaliseAngle(bearing - theta)|: the difference is within (-2 pi, 2 pi).
      L::D off = L::Sub(L::Load(bearing + i), theta);
      off = L::Select(L::Le(off, minus_pi), L::Add(off, two_pi), off);
      off = L::Select(L::Gt(off, pi), L::Sub(off, two_pi), off);
      const L::D angle = L::Abs(off);
      const L::M in = L::And(L::Le(index, last_v), L::And(L::Le(angle, beta), L::Le(d, surface)));
      // ConeCertainty (by reciprocals, as ConeCertaintyModel) and SurfaceLogOdds.
      L::D s = L::Add(L::Load(by_distance + i), L::Mul(L::Mul(L::Sub(beta, angle), inv_beta), quarter));
      s = L::Select(L::Lt(s, half), half, s);
      s = L::Select(L::Gt(s, p_max), p_max, s);
      const L::D odds = LogLanes(L::Div(s, L::Sub(one, s)), cone.log_inv_c, cone.log_log_c);
      L::D v = L::Add(L::LoadFloats(values + i), L::Select(L::Lt(d, free), L::Neg(odds), odds));
      v = L::Select(L::Gt(v, bound_v), bound_v, L::Select(L::Lt(v, minus_bound), minus_bound, v));
      L::StoreFloats(values + i, v, in);
    }
  }
}
