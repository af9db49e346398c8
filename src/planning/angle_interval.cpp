#include <wrench_balancing/planning/angle_interval.hpp>

#include <algorithm>
#include <utility>

namespace wrench_balancing::planning {

AngleIntervalIntersection intersect(const AngleInterval& a, const AngleInterval& b) noexcept {
  AngleIntervalIntersection out;
  if (a.is_full()) {
    out.pieces[0] = b;
    out.count = 1;
    return out;
  }
  if (b.is_full()) {
    out.pieces[0] = a;
    out.count = 1;
    return out;
  }
  // Work in a's offset coordinates: a = [0, wa]; b = [ob, ob + wb], possibly past 2 pi.
  const double wa = a.width;
  const double ob = a.offset_of(b.start);
  const double wb = b.width;
  auto add = [&](double lo, double hi) {
    if (hi >= lo && out.count < 2) {
      out.pieces[out.count++] = AngleInterval::from_start_width(a.start + lo, hi - lo);
    }
  };
  // b's part in [ob, min(ob + wb, 2 pi)) and, if it wraps, [0, ob + wb - 2 pi].
  add(ob, std::min(ob + wb, wa));
  if (ob + wb > kTwoPi) add(0.0, std::min(ob + wb - kTwoPi, wa));
  // Order the pieces counter-clockwise from a.start.
  if (out.count == 2 && a.offset_of(out.pieces[1].start) < a.offset_of(out.pieces[0].start)) {
    std::swap(out.pieces[0], out.pieces[1]);
  }
  return out;
}

}  // namespace wrench_balancing::planning
