#include "rovercosim/terrain/rolling_contact.hpp"

#include <algorithm>
#include <cmath>

namespace rovercosim::terrain {

RollingContact rollingContact(const WheelState& w, double r, double floor) {
  RollingContact c;
  // The contact model is written for a wheel rolling forward. A wheel rolling backward is its
  // mirror image: solve it with v and omega negated and negate the longitudinal results.
  // The rolling sense is the wheel's spin, not its centre's travel: a driven wheel that slides
  // back (slip > 1, e.g. on a slope it cannot climb) keeps digging forward, and its force must
  // stay continuous through v = 0 (pure spinning, s = 1). Deciding by the sign of v instead
  // jumped from the driving branch (s = 1) to the skid branch (s = -1) there, whose traction is
  // about twice as large: it made stick-slip on steep slopes pump the rover uphill.
  // Only a wheel spinning slower than the slip floor is mirrored by its travel (a locked wheel
  // sliding back skids backward).
  const double rw = r * w.omega_rad_s;
  c.backward = std::abs(rw) > floor ? rw < 0.0 : w.v_lon_m_s != 0.0 ? w.v_lon_m_s < 0.0 : rw < 0.0;
  c.dir = c.backward ? -1.0 : 1.0;
  c.slip = longitudinalSlip(c.dir * w.v_lon_m_s, c.dir * w.omega_rad_s, r, floor);
  c.beta = w.v_lat_m_s / c.slip.reference_speed_m_s;
  // The contact is the rolling (asymmetric) one as soon as the wheel travels *or spins*: a
  // driven wheel at high slip digs its own front even when its centre creeps at a few mm/s
  // (the climbing rover travels at 7-10 mm/s at 85-90 % slip; fading by |v| alone removed
  // most of its compaction resistance and doubled its traction, docs/NOTES.md).
  // The spin counts from one floor up (full at two): the few 0.1 mm/s of servo jitter of a
  // held wheel must not reshape its contact, or a rover at rest bounces.
  const double spin = std::clamp((std::abs(rw) - floor) / floor, 0.0, 1.0);
  c.travel_factor = std::min(1.0, std::max(std::abs(w.v_lon_m_s) / floor, spin));
  c.shear_factor = std::min(1.0, std::max({std::abs(rw), std::abs(w.v_lon_m_s), std::abs(w.v_lat_m_s)}) / floor);
  return c;
}

}  // namespace rovercosim::terrain
