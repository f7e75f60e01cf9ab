// The SIMD batch kernel of the analytic backend: capsule-set vs capsule-set signed distances
// over blocks of 8 lanes (structure of arrays), with lower-bound pruning, compiled for
// AVX-512, AVX2 and SSE2 and chosen at run time. Plain arrays only: no Eigen crosses here.
// Internal to the analytic backend (not installed); its tests, benchmarks and the Python
// module use it from the build tree.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

#include "hriprox/analytic/simd_path.hpp"

namespace hriprox::analytic {

inline constexpr std::uint32_t kLanes = 8;  // capsules per block, whatever the instruction set
inline constexpr std::uint32_t kNoSlot = std::numeric_limits<std::uint32_t>::max();

// Eight capsules, one per lane. Padding lanes have radius −inf, so every distance to them is
// +inf and no lower bound lets them through: no scalar tail. (Bounding spheres on top of the
// boxes were tried: on the benchmark scenes they pruned not one more block.)
struct alignas(64) CapsuleBlock {
  double ax[kLanes], ay[kLanes], az[kLanes];  // segment start a
  double dx[kLanes], dy[kLanes], dz[kLanes];  // segment direction b − a
  double inv_dd[kLanes];                      // 1 / |b − a|², 0 for a point
  double radius[kLanes];                      // dynamic radius
  double lox[kLanes], loy[kLanes], loz[kLanes];  // axis-aligned box of the segment
  double hix[kLanes], hiy[kLanes], hiz[kLanes];
};

// A read-only view of one actor's enabled capsules ("slots", in link order).
struct CapsuleSetView {
  const CapsuleBlock* blocks = nullptr;
  std::uint32_t count = 0;         // real slots; blocks hold ceil(count / kLanes) blocks
  double lo[3] = {0, 0, 0};        // box of every segment
  double hi[3] = {0, 0, 0};
  double max_radius = 0.0;
  // Largest coordinate magnitude plus largest radius: rounding errors of the kernel are a few
  // ulps of this, and lower bounds are widened by kBoundSlack times it to stay conservative.
  double scale = 0.0;
};

// Relative slack of the lower bounds: far above the kernels' rounding (≈ 1e-15 of the scale),
// far below anything that matters for pruning.
inline constexpr double kBoundSlack = 1e-10;

// Minimum query: the lexicographically first (value, slot_a, slot_b) over all slot pairs with
// value <= bound. With pruning, pairs whose lower bound exceeds the best so far are skipped;
// the answer is bit-for-bit the one without pruning.
struct MinimumQuery {
  double bound = std::numeric_limits<double>::infinity();
  std::uint32_t seed_a = kNoSlot;  // a pair to evaluate first (last frame's winner)
  std::uint32_t seed_b = kNoSlot;
  bool prune = true;
  double* scratch = nullptr;  // room for a's padded slots (row lower bounds)
};

struct MinimumAnswer {
  double value = std::numeric_limits<double>::infinity();
  std::uint32_t a = kNoSlot;  // kNoSlot when no pair is within the bound
  std::uint32_t b = kNoSlot;
  std::uint64_t tests = 0;  // real (non-padding) pairs evaluated
};

struct Kernels {
  SimdPath path;
  const char* name;
  void (*minimum)(const CapsuleSetView& a, const CapsuleSetView& b, const MinimumQuery& query,
                  MinimumAnswer& answer);
  // Per slot of a: the first slot of b with the smallest value <= bound (kNoSlot if none), its
  // value in best_value[i] (+inf if none); both arrays have room for a's padded slots. Pruned
  // like minimum. Returns the pair tests.
  std::uint64_t (*rowMinima)(const CapsuleSetView& a, const CapsuleSetView& b, double bound,
                             bool prune, double* best_value, std::uint32_t* best_slot);
  // Values of slot `row` of a against every slot of b (out has room for all padded lanes of
  // b); blocks in which no lane's lower bound is within `bound` are not evaluated and read
  // +inf. Returns the pair tests.
  std::uint64_t (*rowValues)(const CapsuleSetView& a, std::uint32_t row, const CapsuleSetView& b,
                             double bound, double* out);
  // Lane-wise pairs: out[k·8 + l] = value of (a[k] lane l, b[k] lane l) for k < blocks.
  void (*lanePairs)(const CapsuleBlock* a, const CapsuleBlock* b, std::size_t blocks, double* out);
  // Packs count capsules (7 doubles each: a, b, radius; capsule links[s] into slot s; links
  // holds whole blocks, padded with any valid index) into
  // ceil(count / 8) blocks, padding the last, and writes the set's bounds to summary:
  // lo[3], hi[3], max_radius, max |coordinate|.
  void (*pack)(const double* capsules, const std::uint32_t* links, std::uint32_t count,
               CapsuleBlock* blocks, double* summary);
};

// The kernels of one path; throws std::invalid_argument if this CPU cannot run it.
const Kernels& kernels(SimdPath path);
inline const Kernels& bestKernels() { return kernels(bestSimdPath()); }

}  // namespace hriprox::analytic
