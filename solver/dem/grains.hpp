#pragma once
// Stores of the discrete elements (architecture.md rule 2: one vector per attribute). SI, per unit
// thickness: a disk of radius r and solid density rho_s has mass rho_s pi r^2 (kg/m) and inertia m r^2 / 2.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace suffosion::dem {

// What of a grain's motion is prescribed (a grip, a platen row): its velocity component is held.
inline constexpr std::uint8_t drive_x = 1, drive_y = 2, drive_rotation = 4, drive_all = 7;

struct Grains {
  std::vector<double> x, y, vx, vy, omega;  // m, m/s, rad/s
  std::vector<double> r, mass, inertia;     // m, kg/m, kg m
  std::vector<double> fx, fy, torque;       // N/m, N: total load of the last force evaluation
  std::vector<std::uint8_t> driven;         // bits of drive_x, drive_y, drive_rotation: prescribed, not integrated
  // Loads held from outside (the fluid of the coupling), added at every force evaluation; empty when the
  // grains are dry, and then they cost nothing.
  std::vector<double> ext_fx, ext_fy, ext_torque;

  std::size_t size() const { return x.size(); }
  void add(double px, double py, double radius, double density) {
    x.push_back(px);
    y.push_back(py);
    vx.push_back(0.0);
    vy.push_back(0.0);
    omega.push_back(0.0);
    r.push_back(radius);
    const double m = density * M_PI * radius * radius;
    mass.push_back(m);
    inertia.push_back(0.5 * m * radius * radius);
    fx.push_back(0.0);
    fy.push_back(0.0);
    torque.push_back(0.0);
    driven.push_back(0);
    if (!ext_fx.empty()) ext_fx.push_back(0.0), ext_fy.push_back(0.0), ext_torque.push_back(0.0);
  }
  // Keeps the grains whose flag is set, in order.
  void keep(const std::vector<std::uint8_t>& flag);
};

// A straight wall segment from (x0, y0) to (x1, y1), moving rigidly at (vx, vy). `fx, fy` is the force the
// grains exert on it (N/m), summed at each force evaluation.
struct Wall {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  double vx = 0, vy = 0;
  double fx = 0, fy = 0;
};

// Where and when a bond broke: the midpoint of its grains' centres (m) at the DEM time of the evaluation
// that broke it (s). Kept for the bond's life and after it (grains removed later take their bonds, not
// their breaks): the damage map of a run, fixed in space, which the grains' later motion does not move.
struct BondBreak {
  double time, x, y;
};

// Bonds between grain pairs, as a structure of arrays. A bond is intact until it breaks; then it is a
// plain frictional contact for ever after (broken_ never returns to 0).
struct Bonds {
  std::vector<std::int32_t> i, j;
  std::vector<double> rest_length;  // d0, m
  std::vector<double> xi;           // tangential spring elongation, m
  std::vector<double> theta;        // relative rotation, rad
  std::vector<double> damage;       // D in [0, 1]
  std::vector<std::uint8_t> broken;
  // Loads of the last evaluation (for failure, stress and pictures): tension-positive normal force,
  // tangential force on j, moment on j.
  std::vector<double> fn, ft, moment;

  std::size_t size() const { return i.size(); }
  void add(std::int32_t a, std::int32_t b, double d0) {
    i.push_back(a);
    j.push_back(b);
    rest_length.push_back(d0);
    xi.push_back(0.0);
    theta.push_back(0.0);
    damage.push_back(0.0);
    broken.push_back(0);
    fn.push_back(0.0);
    ft.push_back(0.0);
    moment.push_back(0.0);
  }
};

}  // namespace suffosion::dem
