// The table of the gravity kernels of one instruction set (internal to lib/gravity; see
// isa.hpp): the hot loops of the synthesis (field.cpp), of all harmonics of a point
// (solid.cpp) and of the design-matrix row (basis.cpp), compiled once per path from
// kernels.cpp, each copy inside its own namespace.
//
// The kernels see plain views (pointers into the callers' tables and per-thread scratch), so
// that a copy compiled for AVX-512 uses nothing that another translation unit compiled for
// the baseline also defines: everything kernels.cpp and this header define has internal
// linkage, except each copy's table (graceloop::gravity::detail::isa_<path>::table). The test
// gravity.kernel_symbols checks this on the object files.
#pragma once

#include <cstddef>

#include "gravity/isa.hpp"
#include "gravity/solid.hpp"

namespace graceloop::gravity::detail {

/// Orders per vector in the weight tables and the kernels.
constexpr int kLanes = 4;

/// Orders rounded up to whole vectors (static: each kernel copy has its own).
static constexpr std::size_t padded(int count) { return static_cast<std::size_t>((count + kLanes - 1) / kLanes * kLanes); }

/// Position of the real weight of output q at padded position `at` (= row offset + m) of a
/// table with `outputs` outputs: the weights are interleaved per block of 4 orders,
/// [Re G_0 (4), Im G_0 (4), Re G_1 (4), ...], so that the kernel reads one stream; the
/// imaginary weight is kLanes further. (static: each kernel copy has its own.)
static constexpr std::size_t weight_at(int outputs, int q, std::size_t at) {
  return (at / kLanes * 2 * static_cast<std::size_t>(outputs) + 2 * static_cast<std::size_t>(q)) * kLanes + at % kLanes;
}

/// The recursion coefficients of Recurrence: a_nm, b_nm in triangular row-major order, c_m.
struct RecurrenceView {
  const double* a;
  const double* b;
  const double* c;
};

/// A weight table (WeightTable of field.hpp): Ebar to degree lmax, rows n at row[n] (padded to
/// 4 orders), weights g in the layout of weight_at(), a_nm and b_nm in the padded layout.
struct TableView {
  int lmax;
  const std::size_t* row;
  const double* g;
  const double* a;
  const double* b;
  const double* c;  ///< sectorial coefficients c_m, m = 0..lmax
};

/// Weights that replace the rows 0..rows of a table: base + w rate (the time-variable field's
/// interval), in the table's layout.
struct PrefixView {
  const double* base;
  const double* rate;
  int rows;
  double w;  ///< (t - t_k)/h [1]
};

/// Per-thread scratch of a kernel call: sre, sim, sexp of size lmax+1 (sectorials), rows of
/// size 6 (padded(lmax+1) + kLanes) (synthesis only).
struct Workspace {
  double* sre;
  double* sim;
  int* sexp;
  double* rows;
};

/// The design-matrix row (BasisGradient): per (n, m), n <= nmax, the folded factors
/// -alpha_plus/2, alpha_minus/2, -alpha_z [m/s^2]; v, w the harmonics to degree nmax+1.
struct BasisView {
  int nmax;
  const double* ap;
  const double* am;
  const double* az;
  const double* v;
  const double* w;
};

/// One instruction set's kernels.
struct Kernels {
  /// out[0..3] = U, a_x, a_y, a_z (the 4 outputs of the table).
  void (*acceleration)(const TableView& t, const PointTerms& p, const Workspace& s, double* out);
  /// The same with the rows 0..pre.rows of the weights from the prefix.
  void (*acceleration_tv)(const TableView& t, const PrefixView& pre, const PointTerms& p, const Workspace& s,
                          double* out);
  /// out[0..9] = U, a, T_xx, T_xy, T_xz, T_yy, T_yz, T_zz (the 10 outputs of the table).
  void (*gradient)(const TableView& t, const PointTerms& p, const Workspace& s, double* out);
  /// All Ebar_nm, n <= lmax, into v[tri(n,m)], w[tri(n,m)] (solid_harmonics of solid.hpp).
  void (*solid_harmonics)(const RecurrenceView& rec, const PointTerms& p, int lmax, const Workspace& s, double* v,
                          double* w);
  /// e . grad of every basis function into dc, ds (BasisGradient::projected of basis.hpp).
  void (*basis_projected)(const BasisView& b, double ex, double ey, double ez, double* dc, double* ds);
};

/// The table of a path this build holds (PreconditionError for another).
const Kernels& kernels(Isa isa);

// One table per compiled copy (kernels.cpp; only those of this build are defined).
namespace isa_sse2 { extern const Kernels table; }
namespace isa_avx2 { extern const Kernels table; }
namespace isa_avx512 { extern const Kernels table; }
namespace isa_native { extern const Kernels table; }

}  // namespace graceloop::gravity::detail
