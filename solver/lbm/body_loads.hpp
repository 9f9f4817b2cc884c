#pragma once
// The fluid's loads on moving bodies, summed in an order that the lattice alone fixes, so that the loads
// (and with them a coupled run) come out the same to the last bit whichever rows each thread sweeps, at
// any thread count. Floating-point addition is not associative: summed per thread and then over threads,
// a body cut by a block boundary got a sum that depended on where the boundary lay, so the rows could not
// be re-balanced between threads as the work moved (see Lattice::partition_rows).
//
// Rows are grouped into load blocks of load_block_rows rows (the last may be shorter); a thread sweeps whole
// blocks. Within a row the links into one body come in runs (node order), each summed from zero. Body b's
// load is
//   sum over blocks k, in ascending order, of  L_k(b) = (A_k(b) + F_k(b)) + E_k(b),
// A_k: the runs of the block's inner rows, added one by one in row order; F_k and E_k: the runs of its
// first and of its last row, each summed from zero. The first and last rows are apart because a thread fixes
// the links of its range's first and last rows after the others (they wait for the neighbouring threads).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace suffosion::lbm {

// Force (lattice momentum per step) and torque (about the body centre) exerted by the fluid on a body.
struct BodyLoad {
  double fx = 0, fy = 0, torque = 0;
  BodyLoad& operator+=(const BodyLoad& o) {
    fx += o.fx, fy += o.fy, torque += o.torque;
    return *this;
  }
};

inline constexpr int load_block_rows = 8;

inline int load_blocks(int rows) { return (rows + load_block_rows - 1) / load_block_rows; }

// Where a row's runs go in its block's sum.
enum class BlockPart : std::uint8_t { inner, first, last };

inline BlockPart block_part(int y, int rows) {
  if (y % load_block_rows == 0) return BlockPart::first;
  const int block_end = (y / load_block_rows + 1) * load_block_rows;
  return y == (block_end < rows ? block_end : rows) - 1 ? BlockPart::last : BlockPart::inner;
}

// One block's L_k of each body it touched, in the order of first touch.
struct BodyPartial {
  std::int32_t body;
  BodyLoad load;
};

// The three sums of one load block, dense over the bodies; emptied by emit.
class BlockLoadSum {
 public:
  void resize(std::size_t bodies) {
    if (sums_.size() != bodies) sums_.assign(bodies, Sums{}), touched_.clear();
  }
  void add(BlockPart part, std::int32_t body, const BodyLoad& run) {
    Sums& s = sums_[std::size_t(body)];
    if (!s.touched) s.touched = true, touched_.push_back(body);
    s.part[std::size_t(part)] += run;
  }
  // L_k = (A + F) + E of every touched body, appended to out; the sums are left at zero.
  void emit(std::vector<BodyPartial>& out) {
    for (std::int32_t b : touched_) {
      Sums& s = sums_[std::size_t(b)];
      BodyLoad l = s.part[std::size_t(BlockPart::inner)];
      l += s.part[std::size_t(BlockPart::first)];
      l += s.part[std::size_t(BlockPart::last)];
      out.push_back({b, l});
      s = Sums{};
    }
    touched_.clear();
  }

 private:
  struct Sums {
    BodyLoad part[3];  // indexed by BlockPart
    bool touched = false;
  };
  std::vector<Sums> sums_;
  std::vector<std::int32_t> touched_;
};

}  // namespace suffosion::lbm
