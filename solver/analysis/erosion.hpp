#pragma once
// The erosion analysis of a sinkhole run (physics.md section 6), done by the program where the
// paper's authors used ImageJ and their eyes:
//   - the onset t0 of the surface's collapse, from the surface-level series;
//   - the collapse width lambda, from a horizontal profile at t0;
//   - the top of the cavity over the orifice, from the central column's solid-fraction profile;
//   - the top of the damaged zone over the orifice, from the central column's intact-bond profile;
//   - the regime (stable cavity, dropout, subsidence, or undecided) with its evidence and a confidence.
// Each rule is a plain function of plain series, so that tests can feed it synthetic histories whose answer
// is known. Lengths in m, times in s.
#include <cmath>
#include <string>
#include <vector>

namespace suffosion::analysis {

// ---- t0 ----
// The reference level is the median of the surface over the first `reference_fraction` of the run (at least
// three samples). The surface has caved in at the first sample from which its drop below the reference
// exceeds threshold_diameters grain diameters for `persistence` consecutive samples; t0 is the time of that
// sample. Half a diameter is well above the elastic settling of a loaded cover (micrometres) and below one
// grain layer, the smallest drop one would call a collapse; the persistence rejects a single grain rocking
// at the top.
struct OnsetRule {
  double threshold_diameters = 0.5;
  int persistence = 3;
  double reference_fraction = 0.05;
};

struct Onset {
  bool found = false;
  double t0 = NAN;         // s
  double reference = 0.0;  // m, the undisturbed surface level
  double final_drop = 0.0; // m, reference minus the last surface level
};

Onset detect_onset(const std::vector<double>& time, const std::vector<double>& surface, double grain_diameter,
                   const OnsetRule& rule = {});

// ---- lambda ----
// The loss of solid fraction along x, (phi_ref(x) - phi(x)) / mean(phi_ref), smoothed by a running mean over
// `smoothing_bins`; the collapse zone is the run of bins around `centre` (the orifice's axis) where the loss
// exceeds `threshold`, bridging gaps of one bin; lambda is its width. Default threshold 10 % of the
// undisturbed fraction: above the bin-to-bin noise of a settled packing (a few %), below the loss of a
// cavity that spans a third of the cover.
struct WidthRule {
  double threshold = 0.10;
  int smoothing_bins = 3;
};

struct Width {
  bool found = false;
  double width = 0.0, x_left = 0.0, x_right = 0.0;  // m
  // The zone reaches the profile's first or last bin (the sample's side walls): the sample bounds it, and
  // its width is a lower bound of the collapse's, not a measure of it. (At 4 kPa and Coh 95 the pressure
  // front broke bonds across the paper's whole 40 cm sample: "lambda" 2.97 H.)
  bool at_edge = false;
};

Width collapse_width(const std::vector<double>& x, const std::vector<double>& reference,
                     const std::vector<double>& profile, double centre, const WidthRule& rule = {});

// ---- the surface trough ----
// The crater an engineer would see at the ground: where the cover's surface (profiles.hpp, per horizontal
// bin) has dropped below its first frame by more than `depth_threshold`. The trough is the run of such bins
// (one-bin gaps bridged) that overlaps the orifice, |x - centre| <= half_span; of several, the widest. Its
// width, its largest drop, and its area (the drop integrated over the trough, m^2 per metre of thickness:
// the volume lost at the surface, pores included). Defined for every regime: a subsidence has no lambda
// of its own but always a trough; a stable cavity has none (found = false).
struct Trough {
  bool found = false;
  double depth_threshold = 0.0;                     // m
  double width = 0.0, x_left = 0.0, x_right = 0.0;  // m
  double max_depth = 0.0;                           // m, the largest drop inside the trough
  double area = 0.0;                                // m^2
  bool at_edge = false;                             // it reaches the first or last bin (a side wall)
};

Trough surface_trough(const std::vector<double>& x, const std::vector<double>& reference_surface,
                      const std::vector<double>& surface, double centre, double half_span, double depth_threshold);

// ---- the cavity ----
// The top of the void over the orifice, in m above the floor: scanning the central column's solid fraction
// up from the floor (z = 0), the highest bin reached through bins whose fraction is below `void_fraction` of
// the undisturbed cover's mean (bins 0 <= z < cover_height of the reference frame), bridging gaps of one
// bin (a grain falling through the void); 0 when the bin at the floor is not void. A third of the packing's
// fraction is well below a dilated, flowing packing (about 0.5-0.6 of it where a cover drains as through an
// hourglass) and well above an open vault (under 0.1).
struct CavityRule {
  double void_fraction = 1.0 / 3.0;
};

double cavity_top(const std::vector<double>& z, const std::vector<double>& reference,
                  const std::vector<double>& profile, double cover_height, const CavityRule& rule = {});

// ---- the damage front ----
// The top of the damaged zone over the orifice, in m above the floor: scanning the central column up from
// the floor (z = 0), the highest bin reached through damaged bins, bridging gaps of up to `bridged_bins`
// bins (from the floor too); 0 when none is reached. A bin is damaged when a bond broke in it (the column's
// broken-bond density, analysis/profiles.hpp: damaged_zone_top_of_breaks) or, for runs recorded before
// that have no such profile, when it has lost more than `loss` of its undisturbed intact-bond
// density (the reference frame's: damaged_zone_top). The second also reads a bond whose grains carried it
// into the next bin as lost (in the small scene at 4 kPa its zone rose from the floor at 1 ms, the first
// bond broke at 7 ms); the first does not. This is the front the paper's spatio-temporal diagrams show rising
// from the orifice. The highest broken bond over the orifice is not: bonds that break elsewhere move it (a
// pressure applied at once breaks bonds at the cover's surface within 10 ms: paper_dropout with
// fluid.ramp_time = 0). A column bin (one grain radius high, the orifice wide) holds about 16
// bonds of the paper's cover, so 1 % is any bond lost; two bins are one grain diameter, the spacing of the
// layers of bonds, so the zone is broken bonds in touch from the orifice up. (A loss of 10 % and gaps of one
// bin missed the climb in the paper's dropout: its arches break a bond or two per bin, and the zone reached
// the surface only 5 ms after t0.)
struct FrontRule {
  double loss = 0.01;
  int bridged_bins = 2;
};

double damaged_zone_top(const std::vector<double>& z, const std::vector<double>& reference,
                        const std::vector<double>& bonds, const FrontRule& rule = {});
double damaged_zone_top_of_breaks(const std::vector<double>& z, const std::vector<double>& breaks,
                                  const FrontRule& rule = {});

// ---- regime ----
enum class Regime { stable_cavity, dropout, subsidence, undecided };
const char* regime_name(Regime r);

// The series a classification reads (samples at the same times).
struct ErosionHistory {
  std::vector<double> time;     // s
  std::vector<double> surface;  // m above the floor, over the orifice zone
  std::vector<double> cavity;   // m above the floor: cavity_top of the column profile
  std::vector<double> front;    // m above the floor: the highest broken bond over the orifice (0: none)
  // m above the floor: damaged_zone_top of the column's bond profile; empty for covers without bonds (and runs
  // without bond profiles): the damage front is then the highest broken bond
  std::vector<double> damaged_zone;
  std::vector<double> eroded;   // kg/m
  // Optional (empty, or NaN, for runs recorded in earlier versions): the intact bonds near the orifice that
  // still age under subcritical damage, and 1 / the shortest remaining life among them (1/s; 0: none ages).
  std::vector<double> ageing_bonds, failure_rate;
};

// Rules (physics.md section 6). The damage front is the top of the damaged zone over the orifice (the highest
// broken bond over the orifice in earlier versions): the paper's spatio-temporal diagrams are of force-network
// images, where a broken, unloaded zone goes dark, and both of its regimes break bonds up to the surface before
// the surface moves. What tells them apart is how: in a
// dropout "bonds progressively break from the orifice to the surface" while the surface holds, then the roof
// falls (its Fig. 9); in a subsidence the fracture "propagates rapidly almost throughout the granular
// sample" and then the surface sinks steadily as the cover drains (its Fig. 10). So the rule compares the
// front's climb, from the first broken bond (t_1) to the surface (t_f), with the time the surface then takes
// to cave in (t0 - t_f):
//   the surface has not caved in (no t0):
//     erosion has stopped (less than late_erosion_fraction of the eroded mass in the last late_window of
//     the run), and no bond near the orifice would fail within stability_horizon run lengths at its present
//     load (a vault whose bonds age is only pausing: the paper's cavity case paused 1.4 s at a 6.9 cm
//     vault, then dropped out at 3 s)                    -> stable cavity
//     erosion stopped but such a bond ages, or erosion still going
//                                                         -> undecided (run longer)
//   the surface has caved in at t0; t_f is the first time the damage front comes within
//   front_margin_diameters of the surface:
//     t_f after t0 by more than min_gap_samples samples, or never (the surface sank first): with t_s the
//     first time the surface is down by sinking_diameters (the onset rule at that smaller depth), the hold
//     t_s - t_1 against the sinking t0 - t_s:
//       the hold at least progressive_ratio times the sinking, and the damaged zone from the orifice at t0
//       at least roof_fraction of the cover high         -> dropout (the surface held while the damage
//                                                            advanced from below, then the roof over it fell
//                                                            before the damage reached the surface)
//       otherwise                                         -> subsidence (the surface sank from early on, or
//                                                            the damage stayed in the lower part of the cover)
//     t_f before t0 by more, and the climb t_f - t_1 at least progressive_ratio times t0 - t_f
//                                                         -> dropout (progressive, then collapse)
//     the climb at most 1/progressive_ratio of t0 - t_f  -> subsidence (broken through at once, then drained)
//     between, and the surface down by sinking_diameters before t_f (t_s < t_f)
//                                                         -> subsidence (it sank before the front came)
//     otherwise                                           -> undecided (the climb and the caving-in of
//                                                            comparable length, the surface held until t_f)
//   t_f and t0 within min_gap_samples samples (their order cannot be told): both readings above, the first
//   with the damaged zone of the last sample before the two (not at t0, where it may be at the surface
//   already), the second with the longest caving-in the series allows (min_gap_samples samples; a
//   subsidence only for no climb at all). When they agree    -> that regime (the order does not matter)
//   otherwise                                             -> undecided (record the series more often)
// Confidence in [0, 1]: the order's margin, |t0 - t_f| over ten sample intervals, or the smaller of it and the
// rule's own margin: for a roof that fell, ln(hold / sinking) / ln(progressive_ratio^2); for t_f before t0,
// the climb-to-caving ratio's |ln ratio| / ln(progressive_ratio^2); for a subsidence by t_s < t_f, (t_f - t_s)
// over ten sample intervals (each capped at 1). When the order cannot be told, the smaller of the two
// readings' own margins (the order does not enter). For
// a stable cavity, the smallest of the margins 1 - late erosion / its limit, 1 - final drop / the onset
// threshold and 1 - horizon / the weakest bond's remaining life. The cavity top (cavity_top above) is reported as
// evidence: a vault's height for a cavity.
// Why the hold: the issue's subsidence is a surface that "sinks steadily from early on, before
// the front reaches it", and the paper's criterion is the surface's motion (its Fig. 13: an almost constant
// level while the erosion advances from the bottom, or an almost linear decrease). Read from where bonds
// broke, the paper's dropout case showed the third picture the earlier rule called a subsidence: the damaged
// zone climbed to 0.6 H in 0.5 s under a surface that held to 0.02 mm, then the 5.4 cm roof over it sank as
// a block and broke up as it fell, the damage reaching the surface 20 ms after t0. sinking_diameters = 0.1:
// a fifth of the onset depth, a hundred times the cover's elastic settling. roof_fraction = 0.5: the roof
// that fell was thinner than the damage under it. Both numbers were chosen after seeing that run and its
// ladder (zone at t0 0.59, 0.58 and 0.69 H, hold 7.7, 8.4 and 10.8 times the sinking at 10 and 7 nodes in
// double and 10 in float), so they are not independent of it; the step-loaded subsidences at c = 32 m/s (hold =
// sinking) and the synthetic ones stay subsidences.
struct RegimeRule {
  double front_margin_diameters = 2.0;
  double progressive_ratio = 2.0;
  double sinking_diameters = 0.1;
  double roof_fraction = 0.5;
  double late_window = 0.2;
  double late_erosion_fraction = 0.05;
  double min_gap_samples = 2.0;
  double stability_horizon = 1.0;  // run lengths
  OnsetRule onset;
};

struct RegimeCall {
  Regime regime = Regime::undecided;
  double confidence = 0.0;
  Onset onset;
  // s, t_1: the first broken bond over the orifice (not the damaged zone's start: in runs recorded before
  // the zone is read from the intact bonds' loss, and a bond whose midpoint moves to the next bin
  // reads there as lost, so that zone may rise from the floor before any bond breaks); NaN: none
  double t_first_break = NAN;
  double t_front = NAN;        // s, t_f: the front within the margin of the surface; NaN: never
  double t_sinking = NAN;      // s, t_s: the surface down by sinking_diameters (NaN: not reached)
  double late_erosion = 0.0;   // fraction of the eroded mass eroded in the last window
  double max_cavity = 0.0;     // m, the highest cavity top (before t0 when there is one)
  double max_front = 0.0;      // m, the highest broken bond
  double max_zone = NAN;       // m, the highest top of the damaged zone (NaN: no bond profile)
  double ageing_bonds = NAN;   // at the end of the run (NaN: not recorded)
  double bond_life = NAN;      // s, the shortest remaining life of those bonds at the end (inf: none ages)
  std::string evidence;        // the rule that decided, with its numbers
  // The line of the rule above that made the call, in a few words, for tables over many runs (how often a
  // line decides, the roof's above all: docs/results/paper_cases.md): "no collapse", "roof fell",
  // "surface sank first", "progressive climb", "broken through", "sank before the front", "climb as long
  // as the caving-in", "fewer than two samples"; with the order untold "both orders (A; B)" or "order
  // untold (A; B)", A the surface-first reading's line and B the front-first one's (B may also be "a climb
  // against a caving-in too short to tell").
  std::string decided_by;
};

RegimeCall classify_regime(const ErosionHistory& history, double grain_diameter, const RegimeRule& rule = {});

// The call with one of the rule's numbers moved, the others as given: how much a run's call rests on the
// numbers the rule was set with (sinking_diameters and roof_fraction were chosen after seeing the paper's
// dropout case, see RegimeRule). Each number is moved down and up in turn, as a factor on its value in
// `rule`: progressive_ratio x 0.75 and x 1.5 (1.5 and 3), roof_fraction x 0.8 and x 1.2 (0.4 and 0.6),
// sinking_diameters x 0.5 and x 2 (0.05 and 0.2 d), front_margin_diameters x 0.5 and x 1.5 (1 and 3 d),
// the onset's threshold_diameters x 0.5 and x 2 (t0 at 0.25 and 1 d), late_erosion_fraction x 0.4 and x 2
// (2 and 10 %): twelve calls.
struct RuleVariant {
  std::string key;  // the RegimeRule member, "onset.threshold_diameters" for t0's depth
  double value = 0.0;
  RegimeCall call;
};
std::vector<RuleVariant> regime_sensitivity(const ErosionHistory& history, double grain_diameter,
                                            const RegimeRule& rule = {});

}  // namespace suffosion::analysis
