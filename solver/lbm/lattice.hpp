#pragma once
// D2Q9 TRT lattice-Boltzmann fluid on a rectangle of nx x ny nodes, in lattice units.
//
// Layout (architecture.md rule 2): populations as structure of arrays, slot(i, node) = i * n + node, over a
// frame padded by one ghost node on each side (node = (y + 1) * sx + (x + 1), sx = nx + 2). The frame lets
// the sweep read neighbours without bounds tests; ghost nodes hold periodic copies and boundary values.
//
// Streaming: the AA pattern (Bailey et al. 2009), in place, one copy of the populations:
//   even step: node x reads f_i from slot(i, x), collides, writes f_i* to slot(opp(i), x);
//   odd step:  node x reads f_i from slot(opp(i), x - c_i), collides, writes f_i* to slot(i, x + c_i).
// Each slot is read and written by exactly one node per step, so the sweep is race-free. The sweep runs
// over runs of consecutive fluid nodes ("spans", joined across short solid gaps) and holds no flag test.
// Boundary links are handled apart, from link lists rebuilt only when the mask changes:
//   - half-way bounce-back (Ladd 1994) from solid nodes, fixed inside the sweep one row behind it while
//     the rows are in cache, and from wall sides, with the moving-wall term f_i = f_opp(i)* + 6 w_i
//     (c_i . u_wall), after it;
//   - Zou & He (1997) density (pressure) sides, zero tangential velocity, after the sweep;
//   - periodic sides by ghost copies.
// A node that turns from solid to fluid is refilled with the equilibrium at the mean density of its fluid
// neighbours and the velocity of the body it belonged to (zero for a fixed solid).
//
// Moving solids (the grains of the coupling): a solid node may belong to a body. Links from fluid into a
// body bounce back with the body's surface velocity at the link's midpoint x_b, u_w = U + omega z x (x_b - X),
// and the momentum each link exchanges is summed per body, in the Galilean-invariant form of Wen et al.
// (2014): F = (c_o - u_w) f_o* - (c_i - u_w) f_i, with o the direction into the body, f_o* the population
// sent towards it and f_i = f_o* + 6 w_i (c_i . u_w) the one it returns. The momentum of the fluid a body
// covers is handed to it, and that of the fluid it uncovers (refilled) taken from it.
// Interpolated bounce-back (LatticeConfig::interpolated_bounce_back, bodies with a radius): with q the
// fraction of the link from the fluid node x to the disk's surface, recomputed every step from the body's
// position, the linear rule of Bouzidi, Firdaouss & Lallemand (2001):
//   q < 1/2:  f_i(x) = 2q f_o*(x) + (1 - 2q) f_o*(x + c_i) + 6 w_i (c_i . u_w)
//   q >= 1/2: f_i(x) = f_o*(x) / (2q) + (1 - 1/(2q)) f_i*(x) + 6 w_i (c_i . u_w) / (2q)
// (q = 1/2 is the half-way rule). Links whose node x + c_i is not fluid (q < 1/2), or whose line misses
// the disk (pockets joined to a grain), keep the half-way rule.
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "solver/core/checkpoint.hpp"
#include "solver/lbm/body_loads.hpp"
#include "solver/lbm/trt.hpp"

namespace suffosion::lbm {

enum class Side { west = 0, east = 1, south = 2, north = 3 };
enum class SideType { periodic, wall, pressure };

struct SideCondition {
  SideType type = SideType::wall;
  double density = 1.0;  // lattice density held on a pressure side (rho = 1 + 3 dP / (rho_f c^2))
  double wall_ux = 0.0;  // tangential and normal velocity of a wall side (lattice units)
  double wall_uy = 0.0;
};

struct LatticeConfig {
  int nx = 0, ny = 0;
  double omega_plus = 1.0;
  double omega_minus = 1.0;
  double force_x = 0.0, force_y = 0.0;     // uniform body force density (Guo), lattice units
  std::array<SideCondition, 4> sides{};    // indexed by Side
  double max_lattice_velocity = 0.4;       // |u| above this is reported as an instability
  bool interpolated_bounce_back = false;   // Bouzidi on the links into bodies with a radius (see above)
  double smagorinsky = 0.0;                // C_s of the subgrid viscosity (lbm/trt.hpp); 0: none
};

struct Moments {
  double rho, ux, uy;
};

// A moving body in lattice units: centre in node coordinates (node (x, y) sits at (x, y)), velocity in
// nodes per step, angular velocity in radians per step.
// A moving solid in node coordinates (node (i, j) at (i, j)): centre, velocity, angular velocity, and the
// radius of its disk (nodes) for the interpolated bounce-back (0: half-way bounce-back on its links).
struct Body {
  double x = 0, y = 0, ux = 0, uy = 0, omega = 0;
  double radius = 0;
};

template <class T>
class Lattice {
 public:
  explicit Lattice(const LatticeConfig& config);

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::int64_t steps() const { return steps_; }
  const LatticeConfig& config() const { return config_; }

  // The density held on a pressure side, from the next step on (a pressure ramped in time).
  void set_side_density(Side side, double density) {
    double& held = config_.sides[std::size_t(side)].density;
    if (held != density) held = density, pressure_changed_ = true;
  }

  // Solid mask. Changes take effect at the next step() or update_topology().
  void set_solid(int x, int y, bool solid);
  bool is_solid(int x, int y) const { return flags_[node(x, y)] == solid_flag; }
  std::size_t fluid_nodes() const { return fluid_count_; }
  std::size_t boundary_links() const {
    std::size_t n = 0;
    for (const Row& r : rows_) n += r.links.size() + r.edges.size() + r.moving.size();
    return n;
  }
  // Nodes the sweep reads and writes per step: the fluid nodes and the solid gaps its spans are joined across
  // (rebuild_spans). With a mask finer than a couple of cache lines (a grain packing) it is nearly every node
  // of those rows, so bytes_per_update() x swept_nodes() is the sweep's traffic, not x fluid_nodes().
  std::size_t swept_nodes() const {
    std::size_t n = 0;
    for (const Row& r : rows_)
      for (const Span& s : r.spans) n += std::size_t(s.end - s.begin);
    return n;
  }
  void update_topology();  // rebuild spans and links, refill uncovered nodes, set the boundary slots
  // Fluid nodes with at most one fluid (or pressure-side) neighbour among their eight, as of the last
  // topology update: dead ends that carry no flow (the coupling fills those beside a grain, see Coupler).
  std::vector<std::array<int, 2>> dead_ends() const;

  // Moving bodies. set_owner marks a solid node as part of body `body` (-1: a fixed solid); ownership
  // changes take effect with the mask. bodies() must hold the state of every body before each step.
  void set_owner(int x, int y, std::int32_t body);
  void set_body_node(int x, int y, std::int32_t body);  // set_solid(x, y, true) and set_owner(x, y, body)
  std::int32_t owner(int x, int y) const { return owner_.empty() ? -1 : owner_[node(x, y)]; }
  std::vector<Body>& bodies() { return bodies_; }
  // Loads of the last step, one per body (bodies().size() entries).
  const std::vector<BodyLoad>& body_loads() const { return loads_; }
  // Drops the momentum the mapping has handed over since the last step: for the first mapping of bodies
  // into a fluid at set-up, which is not a physical exchange.
  void forget_mapping_momentum() { pending_.clear(); }

  // Checkpoints (core/checkpoint.hpp): populations, mask, owners, bodies and pending momentum, between
  // steps. load() goes onto a lattice of the same configuration; it rebuilds the spans and links from the
  // mask and sets the boundary slots again (the same values: each is a copy from the fluid side), so that
  // the resumed run continues bit for bit.
  void save(CheckpointWriter& out) const;
  void load(CheckpointReader& in);

  // Every fluid node at equilibrium with the given density and velocity.
  void initialise(double rho, double ux, double uy);
  // Per-node initial state: fn(x, y, rho, ux, uy) fills the three values.
  template <class Fn>
  void initialise_with(Fn&& fn);

  // One time step. Throws InstabilityError (step, node, values) on NaN, non-positive density or a
  // velocity above max_lattice_velocity, detected in the sweep itself.
  void step();

  // Macroscopic fields at a node (force-corrected velocity). Solid nodes give rho = 1, u = 0.
  Moments moments(int x, int y) const;
  // Incoming (post-streaming) population f_i at a fluid node, unshifted; for tests and probes.
  double population(int x, int y, int i) const;
  void set_population(int x, int y, int i, double f);

  double total_mass() const;                        // sum of rho over fluid nodes
  std::array<double, 2> total_momentum() const;     // sum of rho u (without the F/2 correction)

  // Bytes moved from and to memory per fluid-node update by the sweep (AA pattern: 2 * 9 * sizeof(T)).
  static constexpr std::size_t bytes_per_update() { return 2 * 9 * sizeof(T); }

 private:
  static constexpr std::uint8_t fluid_flag = 0, solid_flag = 1, ghost_flag = 2, refill_flag = 3;

  struct Span {
    std::int32_t begin, end;  // node indices, end exclusive
  };
  // A bounce-back link into fluid node x along c_i from a solid source s = x - c_i: `here` = slot(i, x),
  // `there` = slot(opp(i), s). The incoming f_i of x is the f_opp(i)* that x sent towards the wall.
  struct Link {
    std::uint32_t here, there;
  };
  struct EdgeLink {  // a link from outside the box: a wall side (with its velocity) or a solid periodic image
    std::uint32_t here, there;
    T wall_term;  // 6 w_i (c_i . u_wall)
  };
  // A link into a body: `here` as for a Link (`there` follows from it and the direction: there_of), the
  // body, the fluid node's column (its row is the row's) and the direction. 12 bytes: the sweep streams half
  // a million of them a step in the paper's scene, and a rebuilt row copies its list (24 bytes before).
  struct MovingLink {
    std::uint32_t here;
    std::int32_t body;
    std::uint16_t x;
    std::int8_t dir;
    bool behind_fluid;  // node x + c_i is fluid (the interpolated rule for q < 1/2 reads it)
  };
  struct PressureNode {
    std::int32_t node;
    std::int8_t side;
  };
  struct PeriodicPair {
    std::int32_t ghost_slot, interior_slot;
  };

  std::size_t node(int x, int y) const { return std::size_t(y + 1) * std::size_t(sx_) + std::size_t(x + 1); }
  // Slot holding the incoming f_i of `nd` before a step of the given parity.
  std::size_t incoming_slot(std::size_t nd, int i, bool odd) const;
  bool next_odd() const { return (steps_ & 1) != 0; }

  template <bool Odd, bool Force, bool Les>
  bool sweep();  // sweep fused with the inner bounce-back links; true when some node went unstable
  void bounce_rows(int y0, int y1, bool next_odd);  // inner links of rows [y0, y1)
  // Rows of each thread: whole load blocks (body_loads.hpp), split by the modelled work of the rows
  // (row_work_) in the shares that the measured sweep times call for (rebalance).
  void partition_rows(int threads);
  void rebalance();  // after a sweep: shares_ moved towards equal sweep times
  // Periodic fills, edge links, then Zou-He, for the next sweep: of every row, or (only_rows) of those
  // rows only (each pass is idempotent: after a partial rebuild, the other rows' are as they were).
  void apply_edges(bool odd, const std::vector<int>* only_rows = nullptr);
  void apply_pressure(bool odd, const std::vector<int>* only_rows = nullptr);  // the Zou-He nodes alone
  void apply_moving_links(bool odd);  // bounce-back from bodies in every row, and the loads on them
  // The sums of the loads a thread's moving links put on the bodies (body_loads.hpp): the first block of its
  // rows apart, since that block's first row is fixed last; the other blocks one after the other.
  struct ThreadLoads {
    BlockLoadSum held, rolling;
    int held_block = -1, rolling_block = -1;
  };
  // Moving links of row y: the bounce-back with the surface velocity, and the momentum exchanged, added to
  // the sums of the row's load block in `sums` (emitting the block before when the row starts another).
  // The parity and the rule are template arguments of the row's loop, so that the loop holds neither test
  // (before, every link tested both).
  void moving_row(int y, bool next_odd, ThreadLoads& sums, const std::vector<Body>& bodies);
  template <bool NextOdd, bool Interpolated>
  void moving_row_links(int y, ThreadLoads& sums, const std::vector<Body>& bodies);
  void emit_loads(ThreadLoads& sums);  // the blocks still held, into block_partials_
  void sum_block_partials();          // loads_ from block_partials_, block by block
  // One link's bounce-back from body b (the link's body, in the state the bounce-back is to see), before a
  // sweep of parity NextOdd, with the interpolated rule or half-way, on the populations f (f_.get(), read
  // once by the caller); returns the load it puts on b.
  template <bool NextOdd, bool Interpolated>
  BodyLoad moving_link(T* f, const MovingLink& l, int y, const Body& b);
  std::uint32_t there_of(const MovingLink& l) const {
    return std::uint32_t(std::ptrdiff_t(l.here) + there_shift_[l.dir]);
  }
  // The inner and the moving links that row y's last partial rebuild added (Row::new_links, new_moving).
  void bounce_new(int y, bool next_odd);
  void moving_new(int y, bool next_odd);
  template <class L>
  std::size_t link_node(const L& l) const { return std::size_t(l.here) % n_; }  // the fluid node of a link
  // q of a link into body b: the fraction of the link from its fluid node to b's disk (0.5 where unknown).
  double wall_fraction(const MovingLink& l, int y, const Body& b) const;
  void rebuild_spans(int y);  // the sweep spans of row y
  // Links and pressure nodes of row y's nodes in the column intervals `columns` (disjoint, in order), or of
  // the whole row (nullptr).
  void rebuild_links(int y, const std::vector<std::array<int, 2>>* columns);
  // list's entries in `columns` of row y replaced by `fresh` (the same columns' entries, in node order), in
  // one pass; `added` (if given) gets the indices in the merged list of the links that were not there before
  // in the same state.
  template <class E, class NodeOf>
  void merge_rebuilt(std::vector<E>& list, const std::vector<E>& fresh, int y,
                     const std::vector<std::array<int, 2>>& columns, NodeOf node_of,
                     std::vector<std::uint32_t>* added) const;
  void mark_rows(int x, int y);  // node (x, y) changed: its neighbourhood needs rebuilding
  // The mask's and the owners' changes without mark_rows; true when the node changed.
  bool change_flag(int x, int y, bool solid);
  bool change_owner(int x, int y, std::int32_t body);
  void dirty_columns(int y, std::vector<std::array<int, 2>>& out) const;  // runs of row y's dirty columns
  void apply_boundaries(bool odd);   // all of it: every inner link, then apply_edges
  void copy_back_periodic();        // after an odd sweep: ghost slots -> their periodic images
  void zou_he(const PressureNode& p, bool odd);
  void check_stability();  // after a flagged sweep: throws for a fluid node, else clears solid slots
  void refill(std::size_t nd, bool odd);
  // The momentum of node nd's fluid and its torque about its owner's centre, into `out`; false (and `out`
  // untouched) when no body owns the node.
  bool node_momentum(std::size_t nd, bool odd, BodyLoad& out) const;
  void add_mapping_momentum(std::size_t nd, const BodyLoad& j, double sign);  // into pending_, of nd's owner

  LatticeConfig config_;
  int nx_, ny_, sx_, sy_;
  std::size_t n_;  // slots per direction (padded frame size, rounded up for alignment)
  std::ptrdiff_t offset_[9];
  std::ptrdiff_t there_shift_[9];  // slot(opp(i), x - c_i) - slot(i, x)
  TrtRates<T> rates_;
  std::unique_ptr<T[], void (*)(T*)> f_;
  std::vector<std::uint8_t> flags_;
  std::vector<std::size_t> turned_fluid_, turned_solid_;
  std::vector<BodyLoad> covered_momentum_;   // update_topology's scratch: per turned_solid_ node, its momentum
  std::vector<std::uint8_t> covered_owned_;  // and whether a body owns it
  // What the sweep and the boundary passes need, row by row, rebuilt only for rows whose nodes changed.
  struct Row {
    std::vector<Span> spans;
    std::vector<Link> links;          // fixed solids inside the box, fixed within the sweep
    std::vector<EdgeLink> edges;
    std::vector<MovingLink> moving;
    std::vector<PressureNode> pressure;
    std::vector<std::int32_t> dead_ends;  // nodes with at most one open neighbour, in node order
    // Indices in `links` and `moving` of the links the row's last partial rebuild added, to be set before
    // the next sweep (the others hold what the last sweep set: setting them again changed nothing but the
    // last bits, through the compiler's different fusing of multiply-adds at the two call sites).
    std::vector<std::uint32_t> new_links, new_moving;
    std::uint32_t fluid = 0;
  };
  std::vector<Row> rows_;
  // The columns of each row whose links need rebuilding (a node beside them changed), one bit per column:
  // changes apart in a row rebuild their own neighbourhoods, not the stretch between them. (kept
  // at most four intervals per row, joined when closer than 8 columns: in a collapsing cover they grew over
  // most of a row, and their rebuild and the links set again were a quarter of the step in the paper dropout's
  // collapse: perf, 1 thread. What is left there is the copy of each rebuilt row's lists, about a tenth.)
  int dirty_words_ = 0;                    // 64-bit words per row
  std::vector<std::uint64_t> dirty_bits_;  // ny_ rows of dirty_words_ words
  std::vector<std::uint8_t> row_dirty_;    // the row has a dirty column
  // Rows with a node turned fluid outside their spans: their spans are rebuilt (set_solid). (A change of
  // owner, or in a neighbouring row, changes links only.)
  std::vector<std::uint8_t> spans_dirty_;
  bool all_dirty_ = true;
  std::vector<std::int32_t> owner_;           // body of each node (-1 none); empty until set_owner is used
  std::vector<Body> bodies_;
  std::vector<BodyLoad> loads_;
  std::vector<Body> swept_bodies_;            // the bodies as the last sweep's links saw them
  std::vector<BodyLoad> pending_;             // momentum handed over by the mapping since the last step
  std::vector<ThreadLoads> thread_loads_;     // per thread, the sums of the sweep's moving links
  std::vector<std::vector<BodyPartial>> block_partials_;  // per load block, its L_k of each body
  std::size_t moving_count_ = 0;
  std::vector<int> block_begin_;              // rows of thread t: [block_begin_[t], block_begin_[t+1])
  std::vector<double> row_work_;              // modelled work of rows [0, y), y = 0 .. ny_; empty: stale
  std::vector<double> shares_;                // fraction of the modelled work given to each thread
  std::vector<double> thread_busy_;           // seconds each thread spent on its rows in the last sweep
  std::vector<PeriodicPair> periodic_;
  std::size_t fluid_count_ = 0;
  std::int64_t steps_ = 0;
  bool dirty_ = true;
  bool pressure_changed_ = false;  // a side's density changed: its Zou-He nodes are set again before the sweep
};

template <class T>
template <class Fn>
void Lattice<T>::initialise_with(Fn&& fn) {
  update_topology();
  for (int y = 0; y < ny_; ++y)
    for (int x = 0; x < nx_; ++x) {
      double rho = 1.0, ux = 0.0, uy = 0.0;
      fn(x, y, rho, ux, uy);
      const std::size_t nd = node(x, y);
      for (int i = 0; i < 9; ++i)
        f_[incoming_slot(nd, i, next_odd())] = equilibrium_shifted<T>(i, T(rho), T(ux), T(uy));
    }
  apply_boundaries(next_odd());
}

extern template class Lattice<float>;
extern template class Lattice<double>;

}  // namespace suffosion::lbm
