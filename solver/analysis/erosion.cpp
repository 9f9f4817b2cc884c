#include "solver/analysis/erosion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

namespace suffosion::analysis {

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  const std::size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(m), v.end());
  return v[m];
}
}  // namespace

Onset detect_onset(const std::vector<double>& t, const std::vector<double>& s, double d, const OnsetRule& rule) {
  Onset o;
  const std::size_t n = std::min(t.size(), s.size());
  if (n == 0) return o;
  const double t_ref = t.front() + rule.reference_fraction * (t[n - 1] - t.front());
  std::vector<double> early;
  for (std::size_t k = 0; k < n && (t[k] <= t_ref || early.size() < 3); ++k) early.push_back(s[k]);
  o.reference = median(early);
  o.final_drop = o.reference - s[n - 1];
  const double limit = rule.threshold_diameters * d;
  const std::size_t need = std::size_t(std::max(1, rule.persistence));
  std::size_t run = 0;
  for (std::size_t k = 0; k < n; ++k) {
    run = o.reference - s[k] > limit ? run + 1 : 0;
    // the last samples of a run count even when fewer than `need` remain: a collapse at the very end
    if (run == need || (run > 0 && k == n - 1)) {
      o.found = true;
      o.t0 = t[k + 1 - run];
      break;
    }
  }
  return o;
}

Width collapse_width(const std::vector<double>& x, const std::vector<double>& ref, const std::vector<double>& now,
                     double centre, const WidthRule& rule) {
  Width w;
  const std::size_t n = std::min({x.size(), ref.size(), now.size()});
  if (n < 2) return w;
  const double mean_ref = std::accumulate(ref.begin(), ref.begin() + std::ptrdiff_t(n), 0.0) / double(n);
  if (!(mean_ref > 0)) return w;
  std::vector<double> loss(n);
  const int half = std::max(0, rule.smoothing_bins / 2);
  for (std::size_t k = 0; k < n; ++k) {
    double sum = 0.0;
    int count = 0;
    for (int o = -half; o <= half; ++o) {
      const long m = long(k) + o;
      if (m < 0 || m >= long(n)) continue;
      sum += ref[std::size_t(m)] - now[std::size_t(m)];
      ++count;
    }
    loss[k] = sum / count / mean_ref;
  }
  // the bin nearest the centre, then outwards while the loss stays above threshold (one-bin gaps bridged)
  std::size_t c = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (std::abs(x[k] - centre) < std::abs(x[c] - centre)) c = k;
  auto above = [&](long k) { return k >= 0 && k < long(n) && loss[std::size_t(k)] > rule.threshold; };
  if (!above(long(c))) {
    if (above(long(c) - 1)) --c;
    else if (above(long(c) + 1)) ++c;
    else return w;
  }
  long lo = long(c), hi = long(c);
  while (above(lo - 1) || (above(lo - 2) && lo - 2 >= 0)) lo -= above(lo - 1) ? 1 : 2;
  while (above(hi + 1) || (above(hi + 2) && hi + 2 < long(n))) hi += above(hi + 1) ? 1 : 2;
  const double bin = x[1] - x[0];
  w.found = true;
  w.x_left = x[std::size_t(lo)] - 0.5 * bin;
  w.x_right = x[std::size_t(hi)] + 0.5 * bin;
  w.width = w.x_right - w.x_left;
  w.at_edge = lo == 0 || hi == long(n) - 1;
  return w;
}

Trough surface_trough(const std::vector<double>& x, const std::vector<double>& ref, const std::vector<double>& now,
                      double centre, double half_span, double depth_threshold) {
  Trough t;
  t.depth_threshold = depth_threshold;
  const std::size_t n = std::min({x.size(), ref.size(), now.size()});
  if (n < 2) return t;
  const auto deep = [&](long k) { return k >= 0 && k < long(n) && ref[std::size_t(k)] - now[std::size_t(k)] > depth_threshold; };
  const double bin = x[1] - x[0];
  long best_lo = -1, best_hi = -1;
  for (long k = 0; k < long(n);) {
    if (!deep(k)) {
      ++k;
      continue;
    }
    long hi = k;  // extend the run over one-bin gaps
    while (deep(hi + 1) || deep(hi + 2)) hi += deep(hi + 1) ? 1 : 2;
    const double left = x[std::size_t(k)] - 0.5 * bin, right = x[std::size_t(hi)] + 0.5 * bin;
    const bool over_orifice = right >= centre - half_span && left <= centre + half_span;
    if (over_orifice && (best_lo < 0 || hi - k > best_hi - best_lo)) best_lo = k, best_hi = hi;
    k = hi + 1;
  }
  if (best_lo < 0) return t;
  t.found = true;
  t.x_left = x[std::size_t(best_lo)] - 0.5 * bin;
  t.x_right = x[std::size_t(best_hi)] + 0.5 * bin;
  t.width = t.x_right - t.x_left;
  t.at_edge = best_lo == 0 || best_hi == long(n) - 1;
  for (long k = best_lo; k <= best_hi; ++k) {
    const double drop = ref[std::size_t(k)] - now[std::size_t(k)];
    t.max_depth = std::max(t.max_depth, drop);
    t.area += std::max(drop, 0.0) * bin;
  }
  return t;
}

double cavity_top(const std::vector<double>& z, const std::vector<double>& ref, const std::vector<double>& now,
                  double cover_height, const CavityRule& rule) {
  const std::size_t n = std::min({z.size(), ref.size(), now.size()});
  double sum = 0.0;
  std::size_t count = 0, first = n;
  for (std::size_t k = 0; k < n; ++k) {
    if (z[k] < 0.0) continue;
    first = std::min(first, k);
    if (z[k] < cover_height) sum += ref[k], ++count;
  }
  if (count == 0 || !(sum > 0.0)) return 0.0;
  const double limit = rule.void_fraction * sum / double(count);
  auto is_void = [&](std::size_t k) { return k < n && now[k] < limit; };
  if (!is_void(first)) return 0.0;
  std::size_t top = first;
  while (is_void(top + 1) || (top + 2 < n && is_void(top + 2))) top += is_void(top + 1) ? 1 : 2;
  const double bin = n > 1 ? z[1] - z[0] : 0.0;
  return z[top] + 0.5 * bin;
}

namespace {
// The scan of damaged_zone_top over bins 0 .. n - 1 of heights z, `damaged(k)` telling a damaged bin.
template <class Damaged>
double zone_top(const std::vector<double>& z, std::size_t n, Damaged damaged, int bridged_bins) {
  std::size_t first = 0;
  while (first < n && z[first] < 0.0) ++first;
  // From the floor (the bin below `first`, as if damaged) on to the next damaged bin within bridged_bins + 1.
  std::size_t top = first;  // one past the last damaged bin reached
  for (bool reached = true; reached;) {
    reached = false;
    for (std::size_t step = 0; step <= std::size_t(bridged_bins) && !reached; ++step)
      if (top + step < n && damaged(top + step)) top += step + 1, reached = true;
  }
  if (top == first) return 0.0;
  const double bin = n > 1 ? z[1] - z[0] : 0.0;
  return z[top - 1] + 0.5 * bin;
}
}  // namespace

double damaged_zone_top(const std::vector<double>& z, const std::vector<double>& ref, const std::vector<double>& now,
                        const FrontRule& rule) {
  const std::size_t n = std::min({z.size(), ref.size(), now.size()});
  return zone_top(
      z, n, [&](std::size_t k) { return ref[k] > 0.0 && now[k] < (1.0 - rule.loss) * ref[k]; }, rule.bridged_bins);
}

double damaged_zone_top_of_breaks(const std::vector<double>& z, const std::vector<double>& breaks,
                                  const FrontRule& rule) {
  return zone_top(
      z, std::min(z.size(), breaks.size()), [&](std::size_t k) { return breaks[k] > 0.0; }, rule.bridged_bins);
}

const char* regime_name(Regime r) {
  switch (r) {
    case Regime::stable_cavity: return "stable cavity";
    case Regime::dropout: return "dropout";
    case Regime::subsidence: return "subsidence";
    case Regime::undecided: break;
  }
  return "undecided";
}

RegimeCall classify_regime(const ErosionHistory& h, double d, const RegimeRule& rule) {
  RegimeCall c;
  const std::size_t n = std::min({h.time.size(), h.surface.size(), h.cavity.size(), h.front.size(), h.eroded.size()});
  const bool zone = h.damaged_zone.size() >= n;
  const std::vector<double>& front = zone ? h.damaged_zone : h.front;  // what t_f reads
  char buf[640];
  if (n < 2) {
    c.evidence = "fewer than two samples: nothing to classify";
    c.decided_by = "fewer than two samples";
    return c;
  }
  const double t_end = h.time[n - 1], t_begin = h.time.front();
  const double dt_sample = (t_end - t_begin) / double(n - 1);
  c.onset = detect_onset(h.time, h.surface, d, rule.onset);
  for (std::size_t k = 0; k < n; ++k) {
    c.max_front = std::max(c.max_front, h.front[k]);
    if (!c.onset.found || h.time[k] < c.onset.t0) c.max_cavity = std::max(c.max_cavity, h.cavity[k]);
    if (std::isnan(c.t_first_break) && h.front[k] > 0.0) c.t_first_break = h.time[k];
    if (zone) c.max_zone = std::max(std::isnan(c.max_zone) ? 0.0 : c.max_zone, front[k]);
    if (std::isnan(c.t_front) && front[k] > 0.0 && front[k] >= h.surface[k] - rule.front_margin_diameters * d)
      c.t_front = h.time[k];
  }
  // eroded mass in the last window of the run
  const double m_end = h.eroded[n - 1];
  const double t_late = t_end - rule.late_window * (t_end - t_begin);
  std::size_t k_late = 0;
  while (k_late + 1 < n && h.time[k_late] < t_late) ++k_late;
  c.late_erosion = m_end > 0.0 ? (m_end - h.eroded[k_late]) / m_end : 0.0;

  if (!h.failure_rate.empty() && std::isfinite(h.failure_rate[n - 1])) {
    c.ageing_bonds = h.ageing_bonds[n - 1];
    c.bond_life = h.failure_rate[n - 1] > 0.0 ? 1.0 / h.failure_rate[n - 1] : INFINITY;
  }

  if (!c.onset.found) {
    c.decided_by = "no collapse";
    const double drop_margin = 1.0 - c.onset.final_drop / (rule.onset.threshold_diameters * d);
    const double horizon = rule.stability_horizon * (t_end - t_begin);
    if ((m_end <= 0.0 || c.late_erosion <= rule.late_erosion_fraction) && c.bond_life <= horizon) {
      c.regime = Regime::undecided;
      std::snprintf(buf, sizeof buf,
                    "the surface held (final drop %.3g m) and erosion %s (%.3g kg/m, %.1f %% of it in the last "
                    "%.0f %% of the run), but %.0f bonds near the orifice still age: at its present load the "
                    "weakest fails in %.3g s, within %.3g run lengths: run longer to tell a stable cavity from a "
                    "pause before a collapse",
                    c.onset.final_drop, m_end > 0.0 ? "stopped" : "never started", m_end, 100 * c.late_erosion,
                    100 * rule.late_window, c.ageing_bonds, c.bond_life, rule.stability_horizon);
      c.evidence = buf;
      return c;
    }
    // 1 when no bond ages or the record predates the ageing columns (then the evidence says so)
    const double life_margin = std::isnan(c.bond_life) ? 1.0 : 1.0 - horizon / c.bond_life;
    char ageing[160];
    if (std::isnan(c.bond_life))
      std::snprintf(ageing, sizeof ageing, "; bond ageing not recorded (a run recorded before bond ageing was)");
    else if (std::isinf(c.bond_life))
      std::snprintf(ageing, sizeof ageing, "; no bond near the orifice ages");
    else
      std::snprintf(ageing, sizeof ageing, "; %.0f bonds near the orifice age, the weakest with %.3g s left",
                    c.ageing_bonds, c.bond_life);
    if (m_end <= 0.0) {  // the degenerate stable case: said as it is
      c.regime = Regime::stable_cavity;
      c.confidence = std::clamp(std::min(drop_margin, life_margin), 0.0, 1.0);
      std::snprintf(buf, sizeof buf,
                    "no grain was eroded: the cover held intact (a cavity of zero size; final surface drop %.3g m, "
                    "highest broken bond %.3g m%s)",
                    c.onset.final_drop, c.max_front, ageing);
    } else if (c.late_erosion <= rule.late_erosion_fraction) {
      c.regime = Regime::stable_cavity;
      c.confidence = std::clamp(
          std::min({1.0 - c.late_erosion / rule.late_erosion_fraction, drop_margin, life_margin}), 0.0, 1.0);
      std::snprintf(buf, sizeof buf,
                    "the surface held (final drop %.3g m < %.3g m) and erosion stopped (%.1f %% of the eroded "
                    "%.3g kg/m in the last %.0f %% of the run, limit %.0f %%); cavity top at most %.3g m, highest "
                    "broken bond %.3g m%s",
                    c.onset.final_drop, rule.onset.threshold_diameters * d, 100 * c.late_erosion, m_end,
                    100 * rule.late_window, 100 * rule.late_erosion_fraction, c.max_cavity, c.max_front, ageing);
    } else {
      c.regime = Regime::undecided;
      std::snprintf(buf, sizeof buf,
                    "the surface held (final drop %.3g m) but erosion is still going (%.1f %% of the eroded mass "
                    "in the last %.0f %% of the run; cavity top at most %.3g m): run longer to tell a stable "
                    "cavity from a late collapse",
                    c.onset.final_drop, 100 * c.late_erosion, 100 * rule.late_window, c.max_cavity);
    }
    c.evidence = buf;
    return c;
  }
  const double t0 = c.onset.t0;
  const double gap = std::isnan(c.t_front) ? t_end - t0 : c.t_front - t0;  // > 0: the surface sank first
  const double min_gap = rule.min_gap_samples * dt_sample;
  const double order_confidence = std::min(1.0, std::abs(gap) / (10.0 * dt_sample));
  // t_s: the surface down by sinking_diameters (the onset rule at that smaller depth), at t0 at the latest.
  OnsetRule sinking_rule = rule.onset;
  sinking_rule.threshold_diameters = rule.sinking_diameters;
  const Onset sinking = detect_onset(h.time, h.surface, d, sinking_rule);
  c.t_sinking = sinking.found ? std::min(sinking.t0, t0) : t0;
  // The rule read for each order of t0 and t_f: a regime, the margin of its ratio in [0, 1], the evidence.
  struct Reading {
    Regime regime = Regime::undecided;
    double margin = 0.0;
    std::string evidence;
    const char* line = "";  // RegimeCall::decided_by
  };
  // The surface sank first: its hold against its sinking, and the damaged zone under it at sample k_zone.
  auto surface_first = [&](std::size_t k_zone) {
    Reading r;
    const double hold = c.t_sinking - c.t_first_break, sinking_time = t0 - c.t_sinking;
    const double hold_ratio = hold / std::max(sinking_time, dt_sample);
    const double zone_height = front[k_zone], cover = c.onset.reference;
    char before[160];
    if (std::isnan(c.t_front))
      std::snprintf(before, sizeof before,
                    "the damage front never reached it (at most %.3g m above the floor, surface %.3g m)",
                    zone ? c.max_zone : c.max_front, c.onset.reference);
    else
      std::snprintf(before, sizeof before, "the damage front reaching it at t_f = %.4g s", c.t_front);
    if (hold_ratio >= rule.progressive_ratio && zone_height >= rule.roof_fraction * cover) {
      r.regime = Regime::dropout;
      r.line = "roof fell";
      r.margin = std::min(1.0, std::log(hold_ratio) / std::log(rule.progressive_ratio * rule.progressive_ratio));
      std::snprintf(buf, sizeof buf,
                    "the surface held for %.3g s after the first broken bond (t_1 = %.4g s; down by %.2g d only at "
                    "t_s = %.4g s), then sank in %.3g s (%.3g times less) and caved in at t0 = %.4g s, %s; the "
                    "damaged zone had climbed from the orifice to %.3g m (%.2g of the cover): the roof over it fell "
                    "before the damage reached the surface",
                    hold, c.t_first_break, rule.sinking_diameters, c.t_sinking, sinking_time, hold_ratio, t0, before,
                    zone_height, zone_height / cover);
    } else {
      r.regime = Regime::subsidence;
      r.line = "surface sank first";
      r.margin = 1.0;                   // limited by the order alone
      if (std::isnan(c.t_first_break))  // no bond broke over the orifice (a cohesionless cover)
        std::snprintf(buf, sizeof buf, "the surface caved in at t0 = %.4g s, %s (down by %.2g d at t_s = %.4g s)",
                      t0, before, rule.sinking_diameters, c.t_sinking);
      else
        std::snprintf(buf, sizeof buf,
                      "the surface caved in at t0 = %.4g s, %s (down by %.2g d at t_s = %.4g s, %.3g s after the "
                      "first broken bond and %.3g s before t0; the damaged zone from the orifice %.3g m high at "
                      "t0): it sank from early on, or the damage stayed in the lower part of the cover",
                      t0, before, rule.sinking_diameters, c.t_sinking, hold, sinking_time, zone_height);
    }
    r.evidence = buf;
    return r;
  };
  // The front reached the surface first, `caving` s before t0: its climb against that caving-in.
  auto front_first = [&](double caving) {
    Reading r;
    const double climb = c.t_front - c.t_first_break;
    const double ratio = climb / caving;
    r.margin = std::min(
        1.0, std::abs(std::log(std::max(ratio, 1e-12))) / std::log(rule.progressive_ratio * rule.progressive_ratio));
    if (ratio >= rule.progressive_ratio) {
      r.regime = Regime::dropout;
      r.line = "progressive climb";
      std::snprintf(buf, sizeof buf,
                    "the damage front climbed from the orifice (first broken bond at %.4g s) to the surface "
                    "(within %.3g m at t_f = %.4g s) in %.3g s while the surface held, %.3g times the %.3g s the "
                    "surface then took to cave in (t0 = %.4g s): a progressive failure, then collapse",
                    c.t_first_break, rule.front_margin_diameters * d, c.t_front, climb, ratio, caving, t0);
    } else if (ratio <= 1.0 / rule.progressive_ratio) {
      r.regime = Regime::subsidence;
      r.line = "broken through";
      std::snprintf(buf, sizeof buf,
                    "the cover broke through at once (first broken bond at %.4g s, the front at the surface at "
                    "t_f = %.4g s: %.3g s, %s), then the surface sank from t0 = %.4g s, %.3g s later: the cover "
                    "drained downward",
                    c.t_first_break, c.t_front, climb, climb > 0.0 ? "at most half the caving-in" : "in one sample",
                    t0, caving);
    } else if (c.t_sinking < c.t_front) {
      // The climb and the caving-in of comparable length, but the surface was sinking before the front came
      //: the issue's subsidence, a surface that "sinks steadily from early on, before the front
      // reaches it"; in a dropout the surface stays level while the front rises. Margin: the lead of t_s
      // over ten sample intervals.
      r.regime = Regime::subsidence;
      r.line = "sank before the front";
      r.margin = std::min(1.0, (c.t_front - c.t_sinking) / (10.0 * dt_sample));
      std::snprintf(buf, sizeof buf,
                    "the damage front climbed to the surface in %.3g s (t_f = %.4g s) and the surface caved in %.3g "
                    "s later (t0 = %.4g s), a ratio of %.3g between 1/%.3g and %.3g; but the surface was already "
                    "sinking before the front reached it (down by %.2g d at t_s = %.4g s): it sank from early on",
                    climb, c.t_front, caving, t0, ratio, rule.progressive_ratio, rule.progressive_ratio,
                    rule.sinking_diameters, c.t_sinking);
    } else {
      r.margin = 0.0;
      r.line = "climb as long as the caving-in";
      std::snprintf(buf, sizeof buf,
                    "the damage front climbed to the surface in %.3g s (t_f = %.4g s) and the surface caved in %.3g "
                    "s later (t0 = %.4g s): a ratio of %.3g, between 1/%.3g (a cover broken through at once: "
                    "subsidence) and %.3g (a progressive failure: dropout), and the surface held until the front "
                    "reached it (down by %.2g d at t_s = %.4g s)",
                    climb, c.t_front, caving, t0, ratio, rule.progressive_ratio, rule.progressive_ratio,
                    rule.sinking_diameters, c.t_sinking);
    }
    r.evidence = buf;
    return r;
  };
  std::size_t k0 = 0;  // the first sample at or after t0
  while (k0 + 1 < n && h.time[k0] < t0) ++k0;
  if (gap > min_gap || std::isnan(c.t_front)) {
    const Reading r = surface_first(k0);
    c.regime = r.regime;
    c.decided_by = r.line;
    c.confidence = std::min(order_confidence, r.margin);
    c.evidence = r.evidence;
    return c;
  }
  if (gap < -min_gap) {
    const Reading r = front_first(t0 - c.t_front);
    c.regime = r.regime;
    c.decided_by = r.line;
    c.confidence = std::min(order_confidence, r.margin);  // an undecided reading's margin is 0
    c.evidence = r.evidence;
    return c;
  }
  // t0 and t_f closer than min_gap: the order cannot be told. When both readings give one regime, the order
  // does not matter. The surface-first reading then takes the damaged zone in the last sample
  // before the first of the two (at t0 the zone may already be at the surface: a roof is what stood over
  // the damage before it fell). The front-first reading takes the longest caving-in the series allows,
  // min_gap: a climb that is progressive_ratio times that is a dropout at any shorter caving-in too. A
  // subsidence it gives only for a front at the surface in the sample of the first broken bond (no climb):
  // any climb is long against a caving-in of nearly nothing.
  std::size_t k_before = 0;
  while (k_before + 1 < n && h.time[k_before + 1] < std::min(t0, c.t_front)) ++k_before;
  const Reading a = surface_first(k_before);
  Reading b = front_first(min_gap);
  if (b.regime == Regime::subsidence && c.t_front > c.t_first_break) {
    b.regime = Regime::undecided;
    b.line = "a climb against a caving-in too short to tell";
  }
  const std::string lines = std::string(" (") + a.line + "; " + b.line + ")";
  if (a.regime == b.regime) {
    c.regime = a.regime;
    c.decided_by = "both orders" + lines;
    c.confidence = std::min(a.margin, b.margin);
    std::snprintf(buf, sizeof buf,
                  "t0 = %.4g s and t_f = %.4g s are closer than %.3g s (%.0f samples), so their order cannot be "
                  "told, but both orders give a %s. Surface first: ",
                  t0, c.t_front, min_gap, rule.min_gap_samples, regime_name(a.regime));
    c.evidence = buf;
    c.evidence += a.evidence;
    std::snprintf(buf, sizeof buf, ". Front first, caving in at most %.3g s after it: ", min_gap);
    c.evidence += buf;
    c.evidence += b.evidence;
    return c;
  }
  c.regime = Regime::undecided;
  c.confidence = 0.0;
  c.decided_by = "order untold" + lines;
  std::snprintf(buf, sizeof buf,
                "the surface caved in at t0 = %.4g s and the front reached it at t_f = %.4g s: closer than %.3g s "
                "(%.0f samples), the order cannot be told, and the two orders give different regimes (surface "
                "first: %s; front first: %s); record the series more often (output.series_interval)",
                t0, c.t_front, min_gap, rule.min_gap_samples, regime_name(a.regime), regime_name(b.regime));
  c.evidence = buf;
  c.evidence += ". Surface first: ";  // the two readings' own numbers, as when they agree
  c.evidence += a.evidence;
  std::snprintf(buf, sizeof buf, ". Front first, caving in at most %.3g s after it: ", min_gap);
  c.evidence += buf;
  c.evidence += b.evidence;
  return c;
}

std::vector<RuleVariant> regime_sensitivity(const ErosionHistory& h, double d, const RegimeRule& rule) {
  struct Number {
    const char* key;
    double RegimeRule::*member;  // null: the onset's threshold
    double down, up;             // factors on the rule's value
  };
  static constexpr Number numbers[] = {{"progressive_ratio", &RegimeRule::progressive_ratio, 0.75, 1.5},
                                       {"roof_fraction", &RegimeRule::roof_fraction, 0.8, 1.2},
                                       {"sinking_diameters", &RegimeRule::sinking_diameters, 0.5, 2.0},
                                       {"front_margin_diameters", &RegimeRule::front_margin_diameters, 0.5, 1.5},
                                       {"onset.threshold_diameters", nullptr, 0.5, 2.0},
                                       {"late_erosion_fraction", &RegimeRule::late_erosion_fraction, 0.4, 2.0}};
  std::vector<RuleVariant> out;
  for (const Number& n : numbers)
    for (double factor : {n.down, n.up}) {
      RegimeRule moved = rule;
      double& value = n.member ? moved.*n.member : moved.onset.threshold_diameters;
      value *= factor;
      out.push_back({n.key, value, classify_regime(h, d, moved)});
    }
  return out;
}

}  // namespace suffosion::analysis
