#pragma once
// The D2Q9 velocity set, named once (architecture.md rule 13).
//
//   6   2   5        direction i: 0 rest, 1 E, 2 N, 3 W, 4 S, 5 NE, 6 NW, 7 SW, 8 SE
//     . | .          weights w0 = 4/9, w1..4 = 1/9, w5..8 = 1/36; c_s^2 = 1/3 (lattice units)
//   3 - 0 - 1        opposite(i) reverses c_i.
//     . | .
//   7   4   8
namespace suffosion::lbm::d2q9 {

inline constexpr int Q = 9;
inline constexpr int cx[Q] = {0, 1, 0, -1, 0, 1, -1, -1, 1};
inline constexpr int cy[Q] = {0, 0, 1, 0, -1, 1, 1, -1, -1};
inline constexpr int opposite[Q] = {0, 3, 4, 1, 2, 7, 8, 5, 6};
inline constexpr double w[Q] = {4.0 / 9,  1.0 / 9,  1.0 / 9,  1.0 / 9, 1.0 / 9,
                                1.0 / 36, 1.0 / 36, 1.0 / 36, 1.0 / 36};
inline constexpr double cs2 = 1.0 / 3.0;

}  // namespace suffosion::lbm::d2q9
