// The hot loops of the gravity synthesis, compiled once per instruction set (isa.hpp,
// kernels.hpp): lib/gravity/CMakeLists.txt builds this file several times, each copy with its
// own flags and -DGRACELOOP_ISA_NS=isa_<path>, so the code lives here once.
//
// An AVX instruction executed on a CPU without AVX is a crash, so a copy must not share code
// with another: here everything has internal linkage (anonymous namespace) except the copy's
// table, no function of a header is called (only compiler builtins: an inline function of a
// header would be emitted by every copy and the linker would keep any one of them), and there
// are no static initialisers, thread_locals or exceptions (their code would run regardless of
// the CPU). The test gravity.kernel_symbols checks the object files for this.
//
// Recursions: Holmes & Featherstone 2002 (J Geod 76:279) eq. 11-13 for solid harmonics with the
// extended-exponent sectorials of Fukushima 2012 (J Geod 86:271), see solid.hpp; derivative
// rules of Montenbruck & Gill 2000 eq. 3.33 (basis.hpp).
#include "gravity/kernels.hpp"

#ifndef GRACELOOP_ISA_NS
#error "kernels.cpp is compiled once per instruction set with -DGRACELOOP_ISA_NS=isa_<path> (lib/gravity/CMakeLists.txt)"
#endif

namespace graceloop::gravity::detail::GRACELOOP_ISA_NS {
namespace {

/// 4 doubles in a SIMD register (GCC/Clang vector extension), unaligned load/store.
using v4 = double __attribute__((vector_size(32)));
v4 load4(const double* p) {
  v4 v;
  __builtin_memcpy(&v, p, sizeof v);
  return v;
}
void store4(double* p, v4 v) { __builtin_memcpy(p, &v, sizeof v); }
v4 splat(double x) { return v4{x, x, x, x}; }

int imin(int a, int b) { return a < b ? a : b; }
std::size_t uz(int i) { return static_cast<std::size_t>(i); }
/// Row-major triangular index n*(n+1)/2 + m (detail::tri).
std::size_t tri_at(int n, int m) { return uz(n) * uz(n + 1) / 2 + uz(m); }

/// Sectorials Ebar_mm = (re + i im) 2^exp2, m = 0..lmax; returns the first m whose exponent is
/// not 0 (lmax+1 if none) (detail::sectorials of solid.hpp).
int sectorials(const double* c, const PointTerms& p, int lmax, double* re, double* im, int* exp2) {
  double vr = p.rho, vi = 0.0;
  int e = 0;
  int split = lmax + 1;
  re[0] = vr, im[0] = 0.0, exp2[0] = 0;
  for (int m = 1; m <= lmax; ++m) {
    const double nr = c[m] * (p.wx * vr - p.wy * vi);
    const double ni = c[m] * (p.wx * vi + p.wy * vr);
    vr = nr, vi = ni;
    if (__builtin_fabs(vr) + __builtin_fabs(vi) < kScaleDown) {  // keep the mantissa a normal double
      vr *= kScaleUp, vi *= kScaleUp, e -= kScaleBits;
    }
    if (e != 0 && split > lmax) split = m;
    re[m] = vr, im[m] = vi, exp2[m] = e;
  }
  return split;
}

/// Weight k of a table's layout for row n: the table's, or base + w rate within the prefix rows.
template <bool TV>
double weight(const double* g, const PrefixView* pre, int n, std::size_t k) {
  if constexpr (TV)
    if (n <= pre->rows) return pre->base[k] + pre->w * pre->rate[k];
  return g[k];
}

/// Orders below the split, row by row, 4 orders per vector: the V and W rows of degrees n,
/// n-1, n-2 in the scratch, recursion and accumulation fused, the accumulators in registers.
template <int Q, bool TV>
void rows_below_split(const TableView& t, const PrefixView* pre, const PointTerms& p, const Workspace& s, int split,
                      double* out) {
  const int lmax = t.lmax;
  const std::size_t width = padded(lmax + 1) + kLanes;
  double* v[3] = {s.rows, s.rows + width, s.rows + 2 * width};
  double* w[3] = {s.rows + 3 * width, s.rows + 4 * width, s.rows + 5 * width};
  for (std::size_t i = 0; i < 6 * width; ++i) s.rows[i] = 0.0;
  v4 acc[Q];
  for (int q = 0; q < Q; ++q) acc[q] = splat(0.0);
  const v4 trho = splat(p.trho), rho2 = splat(p.rho2);
  const v4 lane = {0, 1, 2, 3};
  for (int n = 0; n <= lmax; ++n) {
    double *cv = v[n % 3], *cw = w[n % 3];
    const double *pv = v[(n + 2) % 3], *pw = w[(n + 2) % 3];
    const double *ppv = v[(n + 1) % 3], *ppw = w[(n + 1) % 3];
    const std::size_t off = t.row[n];
    const double* a = t.a + off;
    const double* b = t.b + off;
    const int mrec = imin(n, split);        // orders from the column recursion
    const int mlim = imin(n + 1, split);    // orders summed in this row
    const int blocks = (mlim + kLanes - 1) / kLanes;
    const double sect_v = n < split ? s.sre[n] : 0.0;
    const double sect_w = n < split ? s.sim[n] : 0.0;
    for (int bi = 0; bi < blocks; ++bi) {
      const int m0 = bi * kLanes;
      // Holmes & Featherstone 2002 eq. 11 for solid harmonics, 4 orders at once
      const v4 fa = load4(a + m0) * trho, fb = load4(b + m0) * rho2;
      v4 cvv = fa * load4(pv + m0) - fb * load4(ppv + m0);
      v4 cww = fa * load4(pw + m0) - fb * load4(ppw + m0);
      if (bi == blocks - 1) {  // the sectorial (m = n) and orders beyond the split
        const v4 m = lane + static_cast<double>(m0);
        const v4 zero = splat(0.0);
        cvv = m < static_cast<double>(mrec) ? cvv : (m == static_cast<double>(n) ? zero + sect_v : zero);
        cww = m < static_cast<double>(mrec) ? cww : (m == static_cast<double>(n) ? zero + sect_w : zero);
      }
      store4(cv + m0, cvv);
      store4(cw + m0, cww);
      const std::size_t at = (off + uz(m0)) * 2 * Q;
      if constexpr (TV) {
        if (n <= pre->rows) {
          const double *bb = pre->base + at, *rb = pre->rate + at;
          const v4 wv = splat(pre->w);
          for (int q = 0; q < Q; ++q)
            acc[q] += (load4(bb + 8 * q) + wv * load4(rb + 8 * q)) * cvv -
                      (load4(bb + 8 * q + 4) + wv * load4(rb + 8 * q + 4)) * cww;
          continue;
        }
      }
      for (int q = 0; q < Q; ++q) acc[q] += load4(t.g + at + 8 * q) * cvv - load4(t.g + at + 8 * q + 4) * cww;
    }
  }
  for (int q = 0; q < Q; ++q) out[q] = (acc[q][0] + acc[q][1]) + (acc[q][2] + acc[q][3]);
}

/// Orders from the split on (extended-exponent sectorials: high orders near the poles), column
/// by column with R_nm = Ebar_nm / Ebar_mm rescaled by 2^-kScaleBits past 2^kScaleBits.
template <int Q, bool TV>
void columns_from_split(const TableView& t, const PrefixView* pre, const PointTerms& p, const Workspace& s,
                        int split, double* out) {
  for (int m = split; m <= t.lmax; ++m) {
    const double mr = s.sre[m], mi = s.sim[m];
    if (mr == 0.0 && mi == 0.0) continue;  // exactly on the axis: no contribution
    int e = s.sexp[m];
    double cr[Q] = {}, ci[Q] = {};
    double r1 = 1.0, r2 = 0.0;
    for (int n = m; n <= t.lmax; ++n) {
      const std::size_t at = t.row[n] + uz(m);
      if (n > m) {
        const double r0 = t.a[at] * p.trho * r1 - t.b[at] * p.rho2 * r2;
        r2 = r1, r1 = r0;
        if (__builtin_fabs(r1) > kScaleUp) {
          r1 *= kScaleDown, r2 *= kScaleDown, e += kScaleBits;
          for (int q = 0; q < Q; ++q) cr[q] *= kScaleDown, ci[q] *= kScaleDown;
        }
      }
      for (int q = 0; q < Q; ++q) {
        const std::size_t k = weight_at(Q, q, at);
        cr[q] += weight<TV>(t.g, pre, n, k) * r1, ci[q] += weight<TV>(t.g, pre, n, k + kLanes) * r1;
      }
    }
    for (int q = 0; q < Q; ++q) out[q] += __builtin_ldexp(cr[q] * mr - ci[q] * mi, e);
  }
}

/// out[q] = sum_{n<=lmax,k<=n} Re[G_q(n,k) Ebar_nk(point)] for the Q outputs of table t (with
/// TV, the weights of rows n <= pre->rows are pre->base + pre->w pre->rate instead).
template <int Q, bool TV>
void synthesize(const TableView& t, const PrefixView* pre, const PointTerms& p, const Workspace& s, double* out) {
  const int split = sectorials(t.c, p, t.lmax, s.sre, s.sim, s.sexp);
  rows_below_split<Q, TV>(t, pre, p, s, split, out);
  columns_from_split<Q, TV>(t, pre, p, s, split, out);
}

void acceleration(const TableView& t, const PointTerms& p, const Workspace& s, double* out) {
  synthesize<4, false>(t, nullptr, p, s, out);
}
void acceleration_tv(const TableView& t, const PrefixView& pre, const PointTerms& p, const Workspace& s, double* out) {
  synthesize<4, true>(t, &pre, p, s, out);
}
void gradient(const TableView& t, const PointTerms& p, const Workspace& s, double* out) {
  synthesize<10, false>(t, nullptr, p, s, out);
}

/// Row n of all harmonics for the orders below the split, 4 orders per vector.
void harmonic_row(const RecurrenceView& rec, const PointTerms& p, int n, int split, const Workspace& s, double* v,
                  double* w) {
  const int mrec = imin(n, split);
  double* __restrict cv = v + tri_at(n, 0);
  double* __restrict cw = w + tri_at(n, 0);
  if (mrec > 0) {
    const double* __restrict pv = v + tri_at(n - 1, 0);
    const double* __restrict pw = w + tri_at(n - 1, 0);
    const double* __restrict ppv = v + tri_at(n >= 2 ? n - 2 : 0, 0);
    const double* __restrict ppw = w + tri_at(n >= 2 ? n - 2 : 0, 0);
    const double* __restrict a = rec.a + tri_at(n, 0);
    const double* __restrict b = rec.b + tri_at(n, 0);
    const int mfull = imin(mrec, n - 1);  // orders with both previous rows (row n-2 has m <= n-2)
    int m0 = 0;
    const v4 trho = splat(p.trho), rho2 = splat(p.rho2);
    for (; m0 + 4 <= mfull; m0 += 4) {  // 4 orders at once
      const v4 fa = load4(a + m0) * trho, fb = load4(b + m0) * rho2;
      store4(cv + m0, fa * load4(pv + m0) - fb * load4(ppv + m0));
      store4(cw + m0, fa * load4(pw + m0) - fb * load4(ppw + m0));
    }
    for (int m = m0; m < mfull; ++m) {
      const double fa = a[m] * p.trho, fb = b[m] * p.rho2;
      cv[m] = fa * pv[m] - fb * ppv[m];
      cw[m] = fa * pw[m] - fb * ppw[m];
    }
    if (mrec == n) {  // m = n-1: Ebar_{n,n-1} = a_{n,n-1} t rho Ebar_{n-1,n-1}
      cv[n - 1] = a[n - 1] * p.trho * pv[n - 1];
      cw[n - 1] = a[n - 1] * p.trho * pw[n - 1];
    }
  }
  if (n < split) cv[n] = s.sre[n], cw[n] = s.sim[n];
}

/// Column m >= split of all harmonics, with rescaled R_nm = Ebar_nm / Ebar_mm.
void harmonic_column(const RecurrenceView& rec, const PointTerms& p, int m, int lmax, const Workspace& s, double* v,
                     double* w) {
  const double mr = s.sre[m], mi = s.sim[m];
  int e = s.sexp[m];
  double r1 = 1.0, r2 = 0.0;  // R_{n-1,m}, R_{n-2,m}
  for (int n = m; n <= lmax; ++n) {
    if (n > m) {
      const double r0 = rec.a[tri_at(n, m)] * p.trho * r1 - rec.b[tri_at(n, m)] * p.rho2 * r2;
      r2 = r1, r1 = r0;
      if (__builtin_fabs(r1) > kScaleUp) r1 *= kScaleDown, r2 *= kScaleDown, e += kScaleBits;
    }
    v[tri_at(n, m)] = __builtin_ldexp(mr * r1, e);
    w[tri_at(n, m)] = __builtin_ldexp(mi * r1, e);
  }
}

void solid_harmonics(const RecurrenceView& rec, const PointTerms& p, int lmax, const Workspace& s, double* v,
                     double* w) {
  const int split = sectorials(rec.c, p, lmax, s.sre, s.sim, s.sexp);
  for (int n = 0; n <= lmax; ++n) harmonic_row(rec, p, n, split, s, v, w);
  for (int m = split; m <= lmax; ++m) harmonic_column(rec, p, m, lmax, s, v, w);
}

/// Row n of the design-matrix kernel: e . grad Ebar_nm for m = 0..n (basis.hpp).
void basis_row(const BasisView& bv, int n, double ex, double ey, double ez, double* dc, double* ds) {
  const double* __restrict v1 = bv.v + tri_at(n + 1, 0);  // row n+1
  const double* __restrict w1 = bv.w + tri_at(n + 1, 0);
  const std::size_t row = tri_at(n, 0);
  const double* __restrict ap = bv.ap + row;
  const double* __restrict am = bv.am + row;
  const double* __restrict az = bv.az + row;
  double* __restrict c = dc + row;
  double* __restrict sn = ds + row;
  // m = 0: e.grad Ebar_n0 = -alpha_plus (ex V_{n+1,1} + ey W_{n+1,1}) - ez alpha_z V_{n+1,0}
  c[0] = ap[0] * (ex * v1[1] + ey * w1[1]) + ez * az[0] * v1[0];
  sn[0] = 0.0;
  // m >= 1: e.grad Ebar_nm = -alpha_plus (ex - i ey)/2 Ebar_{n+1,m+1}
  //                         + alpha_minus (ex + i ey)/2 Ebar_{n+1,m-1} - ez alpha_z Ebar_{n+1,m}
  int m = 1;
  const v4 vx = splat(ex), vy = splat(ey), vz = splat(ez);
  for (; m + 3 <= n; m += 4) {  // 4 orders at once
    const v4 hp = load4(ap + m), hm = load4(am + m), hz = vz * load4(az + m);
    const v4 vp = load4(v1 + m + 1), wp = load4(w1 + m + 1), vm = load4(v1 + m - 1), wm = load4(w1 + m - 1);
    store4(c + m, hp * (vx * vp + vy * wp) + hm * (vx * vm - vy * wm) + hz * load4(v1 + m));
    store4(sn + m, hp * (vx * wp - vy * vp) + hm * (vx * wm + vy * vm) + hz * load4(w1 + m));
  }
  for (; m <= n; ++m) {
    const double hp = ap[m], hm = am[m], hz = ez * az[m];
    const double vp = v1[m + 1], wp = w1[m + 1], vm = v1[m - 1], wm = w1[m - 1];
    c[m] = hp * (ex * vp + ey * wp) + hm * (ex * vm - ey * wm) + hz * v1[m];
    sn[m] = hp * (ex * wp - ey * vp) + hm * (ex * wm + ey * vm) + hz * w1[m];
  }
}

void basis_projected(const BasisView& bv, double ex, double ey, double ez, double* dc, double* ds) {
  for (int n = 0; n <= bv.nmax; ++n) basis_row(bv, n, ex, ey, ez, dc, ds);
}

}  // namespace

/// This copy's kernels (constant-initialised: no code runs at start-up).
constinit const Kernels table{&acceleration, &acceleration_tv, &gradient, &solid_harmonics, &basis_projected};

}  // namespace graceloop::gravity::detail::GRACELOOP_ISA_NS
