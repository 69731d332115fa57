// Copyright 2026 grasp3 maintainers
//
// Redistribution and use in source and binary forms, with or without
// modification, are permitted provided that the following conditions are met:
//
//    * Redistributions of source code must retain the above copyright
//      notice, this list of conditions and the following disclaimer.
//
//    * Redistributions in binary form must reproduce the above copyright
//      notice, this list of conditions and the following disclaimer in the
//      documentation and/or other materials provided with the distribution.
//
//    * Neither the name of the grasp3 maintainers nor the names of its
//      contributors may be used to endorse or promote products derived from
//      this software without specific prior written permission.
//
// THIS SOFTWARE IS PROVIDED BY THE COPYRIGHT HOLDERS AND CONTRIBUTORS "AS IS"
// AND ANY EXPRESS OR IMPLIED WARRANTIES, INCLUDING, BUT NOT LIMITED TO, THE
// IMPLIED WARRANTIES OF MERCHANTABILITY AND FITNESS FOR A PARTICULAR PURPOSE
// ARE DISCLAIMED. IN NO EVENT SHALL THE COPYRIGHT HOLDER OR CONTRIBUTORS BE
// LIABLE FOR ANY DIRECT, INDIRECT, INCIDENTAL, SPECIAL, EXEMPLARY, OR
// CONSEQUENTIAL DAMAGES (INCLUDING, BUT NOT LIMITED TO, PROCUREMENT OF
// SUBSTITUTE GOODS OR SERVICES; LOSS OF USE, DATA, OR PROFITS; OR BUSINESS
// INTERRUPTION) HOWEVER CAUSED AND ON ANY THEORY OF LIABILITY, WHETHER IN
// CONTRACT, STRICT LIABILITY, OR TORT (INCLUDING NEGLIGENCE OR OTHERWISE)
// ARISING IN ANY WAY OUT OF THE USE OF THIS SOFTWARE, EVEN IF ADVISED OF THE
// POSSIBILITY OF SUCH DAMAGE.

// grasp3_core._kernels: the sweep's compiled kernels (docs/kernels.md).  numpy arrays in and
// out; the loops run without the GIL and touch no Python object.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "band_classes.hpp"
#include "bounds.hpp"
#include "clearance.hpp"
#include "intervals.hpp"
#include "listing.hpp"
#include "parallel.hpp"
#include "threshold_heap.hpp"
#include "ties.hpp"
#include "walk.hpp"
#include "zones.hpp"

namespace py = pybind11;

namespace
{
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Ints = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

template<typename T>
std::vector<T> to_vector(const py::array_t<T, py::array::c_style | py::array::forcecast> & a)
{
  return std::vector<T>(a.data(), a.data() + a.size());
}

void check_rows(const py::array & a, py::ssize_t rows, py::ssize_t cols, const char * name)
{
  if (a.ndim() != (cols ? 2 : 1) || a.shape(0) != rows || (cols && a.shape(1) != cols)) {
    throw std::invalid_argument(std::string(name) + " has the wrong shape");
  }
}

void check_kind(int kind)
{
  if (kind < 0 || kind > 2) {
    throw std::invalid_argument("kind must be 0, 1 or 2");
  }
}

void check_factors(const py::array & factors)
{
  if (factors.ndim() != 1 || factors.size() < 1) {
    throw std::invalid_argument("factors has the wrong shape");
  }
}

void check_csr(const Ints & ptr, const Ints & idx, py::ssize_t rows, int64_t n,
  const char * name)
{
  check_rows(ptr, rows + 1, 0, name);
  const int64_t * p = ptr.data();
  if (p[0] != 0 || p[rows] != idx.size()) {
    throw std::invalid_argument(std::string(name) + " is not a CSR list");
  }
  for (py::ssize_t r = 0; r < rows; ++r) {
    if (p[r + 1] < p[r]) {
      throw std::invalid_argument(std::string(name) + " is not a CSR list");
    }
  }
  for (py::ssize_t x = 0; x < idx.size(); ++x) {
    if (idx.data()[x] < 0 || idx.data()[x] >= n) {
      throw std::invalid_argument(std::string(name) + " names a site out of range");
    }
  }
}

void check_sites(const Ints & a, int64_t limit, const char * name)
{
  for (py::ssize_t x = 0; x < a.size(); ++x) {
    if (a.data()[x] < 0 || a.data()[x] >= limit) {
      throw std::invalid_argument(std::string(name) + " names a site out of range");
    }
  }
}

void check_boxes(const py::array & a, py::ssize_t rows, py::ssize_t k, const char * name)
{
  if (a.ndim() != 3 || a.shape(0) != rows || a.shape(1) != k || a.shape(2) != 2) {
    throw std::invalid_argument(std::string(name) + " has the wrong shape");
  }
}

py::array_t<bool> to_bools(const std::vector<uint8_t> & v)
{
  py::array_t<bool> out(v.size());
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

grasp3::Arrangement make_arrangement(
  const Doubles & u, const Doubles & lo, const Doubles & hi, const Ints & edge_class,
  const Doubles & span_lo, const Doubles & span_hi, const Doubles & w, const Doubles & c,
  const Ints & cls, const Ints & up_ptr, const Ints & up_idx, const Ints & on_ptr,
  const Ints & on_idx, const Ints & own_ptr, const Ints & own_idx, double t_eps)
{
  const py::ssize_t n = lo.size(), L = c.size();
  check_rows(u, n, 2, "u");
  check_rows(hi, n, 0, "hi");
  check_rows(edge_class, n, 0, "edge_class");
  check_rows(span_lo, n, 0, "span_lo");
  check_rows(span_hi, n, 0, "span_hi");
  check_rows(w, L, 2, "w");
  check_rows(cls, L, 0, "cls");
  check_csr(up_ptr, up_idx, L, n, "up");
  check_csr(on_ptr, on_idx, L, n, "on");
  check_csr(own_ptr, own_idx, L, n, "own");
  grasp3::ArrangementData d;
  d.n = n;
  d.u = to_vector(u);
  d.lo = to_vector(lo);
  d.hi = to_vector(hi);
  d.edge_class = to_vector(edge_class);
  d.span_lo = to_vector(span_lo);
  d.span_hi = to_vector(span_hi);
  d.w = to_vector(w);
  d.c = to_vector(c);
  d.cls = to_vector(cls);
  d.up_ptr = to_vector(up_ptr);
  d.up_idx = to_vector(up_idx);
  d.on_ptr = to_vector(on_ptr);
  d.on_idx = to_vector(on_idx);
  d.own_ptr = to_vector(own_ptr);
  d.own_idx = to_vector(own_idx);
  d.t_eps = t_eps;
  return grasp3::Arrangement(std::move(d));
}

grasp3::Walk make_walk(const Ints & keys, const Doubles & A, double top, double low,
  double gap_eps)
{
  check_rows(A, A.size(), 0, "A");
  check_sites(keys, A.size(), "keys");
  for (py::ssize_t k = 1; k < A.size(); ++k) {
    if (!(A.data()[k - 1] < A.data()[k])) {
      throw std::invalid_argument("A is not increasing");
    }
  }
  return grasp3::Walk(to_vector(keys), to_vector(A), top, low, gap_eps);
}

py::tuple walk_zone_rows(grasp3::Walk & walk, const Ints & seq, const Ints & nlive,
  const Ints & sptr, const Ints & sidx, int64_t n)
{
  const py::ssize_t rows = nlive.size();
  if (seq.ndim() != 2 || seq.shape(0) != rows) {
    throw std::invalid_argument("seq has the wrong shape");
  }
  check_csr(sptr, sidx, rows, n, "start sets");
  check_sites(seq, 2 * n, "seq");
  const int64_t width = seq.shape(1);
  for (py::ssize_t r = 0; r < rows; ++r) {
    if (nlive.data()[r] < 0 || nlive.data()[r] > width) {
      throw std::invalid_argument("nlive is out of range");
    }
  }
  py::gil_scoped_release release;
  for (py::ssize_t r = 0; r < rows; ++r) {
    const int64_t * p = sptr.data();
    walk.row(sidx.data() + p[r], p[r + 1] - p[r], seq.data() + r * width, nlive.data()[r]);
  }
  return py::make_tuple();
}

py::object best_of(const grasp3::Walk & walk)
{
  if (!walk.found()) {
    return py::none();
  }
  const int64_t * t = walk.triple();
  return py::make_tuple(walk.alpha(), py::make_tuple(t[0], t[1], t[2]));
}

py::array_t<double> pair_thresholds(const Doubles & A, double top, double low)
{
  grasp3::ThresholdHeap heap(A.data(), A.size(), top, low);
  std::vector<double> got;
  while (!heap.empty()) {
    got.push_back(heap.largest());
    heap.advance();
  }
  py::array_t<double> out(got.size());
  std::copy(got.begin(), got.end(), out.mutable_data());
  return out;
}

grasp3::ProductClass product_class(const Doubles & v, const Doubles & w, const Doubles & k,
  const Doubles & cap, const char * name)
{
  const py::ssize_t n = v.size();
  check_rows(w, n, 0, name);
  check_rows(k, n, 0, name);
  check_rows(cap, n, 0, name);
  return grasp3::ProductClass{v.data(), w.data(), k.data(), cap.data(), n};
}

py::tuple search_product(
  const Doubles & vp, const Doubles & wp, const Doubles & kp, const Doubles & capp,
  const Doubles & vq, const Doubles & wq, const Doubles & kq, const Doubles & capq,
  const Doubles & vw, const Doubles & ww, const Doubles & kw, const Doubles & capw,
  double floor, double r_max, int64_t list_max, double rtol)
{
  const grasp3::ProductClass p = product_class(vp, wp, kp, capp, "the class p");
  const grasp3::ProductClass q = product_class(vq, wq, kq, capq, "the class q");
  const grasp3::ProductClass w = product_class(vw, ww, kw, capw, "the class w");
  grasp3::ProductSearch found;
  {
    py::gil_scoped_release release;
    found = grasp3::search_product(p, q, w, floor, r_max, list_max, rtol);
  }
  py::array_t<int64_t> pi(found.pair_i.size()), pj(found.pair_j.size());
  std::copy(found.pair_i.begin(), found.pair_i.end(), pi.mutable_data());
  std::copy(found.pair_j.begin(), found.pair_j.end(), pj.mutable_data());
  return py::make_tuple(found.lo, pi, pj, found.tests);
}

template<typename T>
py::array_t<T> to_array(const std::vector<T> & v)
{
  py::array_t<T> out(v.size());
  std::copy(v.begin(), v.end(), out.mutable_data());
  return out;
}

// An edge grid checked and copied once per part; its queries run without the GIL.
class ClearanceGrid
{
public:
  ClearanceGrid(
    const Doubles & P, const Doubles & Q, const Doubles & lo, const Doubles & hi,
    const Ints & edges, const Ints & start, double ox, double oy, double cell, int64_t nx,
    int64_t ny, double pad, double tiny)
  : P_(to_vector(P)), Q_(to_vector(Q)), lo_(to_vector(lo)), hi_(to_vector(hi)),
    edges_(to_vector(edges)), start_(to_vector(start))
  {
    const py::ssize_t n = P.ndim() == 2 ? P.shape(0) : -1;
    check_rows(P, n, 2, "P");
    check_rows(Q, n, 2, "Q");
    check_rows(lo, n, 2, "lo");
    check_rows(hi, n, 2, "hi");
    if (nx < 1 || ny < 1 || !(cell > 0) || !std::isfinite(cell)) {
      throw std::invalid_argument("the grid has no cells");
    }
    check_csr(start, edges, nx * ny, n, "the grid's cells");
    view_ = grasp3::EdgeGridView{P_.data(), Q_.data(), lo_.data(), hi_.data(), edges_.data(),
      start_.data(), n, ox, oy, cell, nx, ny, pad, tiny};
  }

  py::tuple query(const Doubles & S0, const Doubles & S1, const Doubles & cap,
    const Ints & skip, bool crossings) const
  {
    return measure(S0, S1, cap, skip, crossings, false);
  }

  py::tuple direct(const Doubles & S0, const Doubles & S1, const Doubles & cap,
    const Ints & skip, bool crossings) const
  {
    return measure(S0, S1, cap, skip, crossings, true);
  }

  py::array_t<bool> region(const Doubles & V, const Doubles & orient, const Doubles & S0,
    const Doubles & S1, const Doubles & reach, const Ints & skip, double R, bool strict,
    bool direct) const
  {
    const py::ssize_t B = orient.size();
    if (V.ndim() != 3 || V.shape(0) != B || V.shape(1) < 1 || V.shape(2) != 2) {
      throw std::invalid_argument("V has the wrong shape");
    }
    check_rows(orient, B, 0, "orient");
    check_rows(S0, B, 2, "S0");
    check_rows(S1, B, 2, "S1");
    check_rows(reach, B, 0, "reach");
    if (skip.ndim() != 2 || skip.shape(1) != B) {
      throw std::invalid_argument("skip has the wrong shape");
    }
    std::vector<uint8_t> out(B);
    {
      py::gil_scoped_release release;
      grasp3::region_clear(view_, V.data(), B, V.shape(1), orient.data(), S0.data(), S1.data(),
        reach.data(), skip.data(), skip.shape(0), R, strict, direct, out.data());
    }
    return to_bools(out);
  }

  py::tuple stage(const Doubles & S0, const Doubles & S1, const Doubles & cap,
    const Ints & skip, const Ints & t, const Doubles & m_prev, const Doubles & lip, double R,
    bool strict, bool point_tips, int kind, const Doubles & v, const Doubles & base,
    const Doubles & q1, const Doubles & q2, const Doubles & opmax, const Ints & E1, const Ints & E2,
    double open_hi, double point_tip_clear, const Doubles & factors, bool direct,
    const Doubles & a0, const Doubles & a1, const Doubles & lip_c, const Doubles & turn,
    const Doubles & slack) const
  {
    const py::ssize_t m = cap.size(), B = opmax.size();
    check_rows(cap, m, 0, "cap");
    check_rows(S0, m, 2, "S0");
    check_rows(S1, m, 2, "S1");
    check_rows(t, m, 0, "t");
    check_rows(m_prev, m, 0, "m_prev");
    check_rows(lip, m, 0, "lip");
    if (skip.ndim() != 2 || skip.shape(1) != m) {
      throw std::invalid_argument("skip has the wrong shape");
    }
    check_rows(opmax, B, 0, "opmax");
    check_rows(E1, B, 0, "E1");
    check_rows(E2, B, 0, "E2");
    check_boxes(v, B, 4, "v");
    check_boxes(base, B, 2, "base");
    check_boxes(q1, B, 2, "q1");
    check_boxes(q2, B, 2, "q2");
    check_rows(a0, B, 2, "a0");
    check_rows(a1, B, 2, "a1");
    check_rows(lip_c, B, 0, "lip_c");
    check_rows(turn, B, 0, "turn");
    check_rows(slack, B, 0, "slack");
    check_kind(kind);
    check_factors(factors);
    for (py::ssize_t k = 0; k < m; ++k) {
      if (t.data()[k] < 0 || t.data()[k] >= B) {
        throw std::invalid_argument("a box index is out of range");
      }
    }
    const grasp3::StageRule rule{t.data(), m_prev.data(), lip.data(), R, strict, point_tips,
      kind, a0.data(), a1.data(), lip_c.data(), turn.data(), slack.data()};
    const grasp3::StageBoxes boxes{v.data(), base.data(), q1.data(), q2.data(), opmax.data(),
      E1.data(), E2.data(), open_hi, 0.5 * open_hi, point_tip_clear, factors.data(),
      static_cast<int64_t>(factors.size()) - 1};
    grasp3::StageOut out;
    {
      py::gil_scoped_release release;
      grasp3::clearance_stage(view_, direct, S0.data(), S1.data(), cap.data(), m, skip.data(),
        skip.shape(0), rule, boxes, out);
    }
    return py::make_tuple(to_array(out.sep), to_array(out.margin), to_bools(out.excluded),
        out.work);
  }

private:
  // The grid's query, or every edge (small parts): (sep, witness, work, crossings).
  py::tuple measure(const Doubles & S0, const Doubles & S1, const Doubles & cap,
    const Ints & skip, bool crossings, bool every) const
  {
    const py::ssize_t B = cap.size();
    check_rows(cap, B, 0, "cap");
    check_rows(S0, B, 2, "S0");
    check_rows(S1, B, 2, "S1");
    if (skip.ndim() != 2 || skip.shape(1) != B) {
      throw std::invalid_argument("skip has the wrong shape");
    }
    grasp3::ClearanceOut out;
    {
      py::gil_scoped_release release;
      if (every) {
        grasp3::all_edges(view_, S0.data(), S1.data(), cap.data(), B, skip.data(),
          skip.shape(0), crossings, out);
      } else {
        grasp3::near_clearance(view_, S0.data(), S1.data(), cap.data(), B, skip.data(),
          skip.shape(0), crossings, out);
      }
    }
    return py::make_tuple(to_array(out.sep), to_array(out.witness), out.work,
        to_array(out.cross_q), to_array(out.cross_e));
  }

  std::vector<double> P_, Q_, lo_, hi_;
  std::vector<int64_t> edges_, start_;
  grasp3::EdgeGridView view_{};
};

py::array_t<bool> corners_blocked(const Doubles & v, const Doubles & base, const Doubles & q2,
  const Doubles & E0, const Doubles & E1, const Doubles & opmax, int kind, double open_hi)
{
  const py::ssize_t m = opmax.size();
  check_rows(opmax, m, 0, "opmax");
  check_rows(E0, m, 2, "E0");
  check_rows(E1, m, 2, "E1");
  check_boxes(v, m, 4, "v");
  check_boxes(base, m, 2, "base");
  check_boxes(q2, m, 2, "q2");
  check_kind(kind);
  std::vector<uint8_t> out(m);
  {
    py::gil_scoped_release release;
    grasp3::corners_blocked(v.data(), base.data(), q2.data(), E0.data(), E1.data(),
      opmax.data(), m, kind, open_hi, out.data());
  }
  return to_bools(out);
}

py::array_t<bool> chain_blocks(const Doubles & V, const Doubles & v, const Doubles & anchor,
  const py::array_t<bool, py::array::c_style | py::array::forcecast> & ok,
  const Doubles & factors, double half_open)
{
  const py::ssize_t m = ok.size();
  check_rows(ok, m, 0, "ok");
  check_boxes(V, m, 3, "V");
  check_boxes(v, m, 4, "v");
  check_boxes(anchor, m, 4, "anchor");
  check_factors(factors);
  std::vector<uint8_t> okb(ok.data(), ok.data() + m), out(m);
  {
    py::gil_scoped_release release;
    grasp3::chain_blocks(V.data(), v.data(), anchor.data(), okb.data(), m, factors.data(),
      factors.size() - 1, half_open, out.data());
  }
  return to_bools(out);
}

py::tuple list_thirds(
  const Doubles & A, const Doubles & ux, const Doubles & uy, const Doubles & lo,
  const Doubles & hi, const Ints & p, const Ints & q, const Ints & start, const Ints & count,
  bool corner, bool premise, double angle_eps, double slab_tol, double quick_cross_min)
{
  const py::ssize_t n = A.size(), m = p.size();
  check_rows(ux, n, 0, "ux");
  check_rows(uy, n, 0, "uy");
  check_rows(lo, n, 0, "lo");
  check_rows(hi, n, 0, "hi");
  check_rows(q, m, 0, "q");
  check_rows(start, m, 0, "start");
  check_rows(count, m, 0, "count");
  check_sites(p, n, "p");
  check_sites(q, n, "q");
  for (py::ssize_t x = 0; x < m; ++x) {
    const int64_t a = start.data()[x], c = count.data()[x];
    if (c < 0 || a < 0 || a + c > n) {
      throw std::invalid_argument("a run of thirds is out of range");
    }
  }
  const grasp3::SortedSites s{A.data(), ux.data(), uy.data(), lo.data(), hi.data(), n};
  const grasp3::PairRuns runs{p.data(), q.data(), start.data(), count.data(), m};
  const grasp3::ListingRule rule{corner, premise, angle_eps, slab_tol, quick_cross_min};
  std::vector<int64_t> P, Q, R;
  std::vector<double> alpha;
  {
    py::gil_scoped_release release;
    grasp3::list_thirds(s, runs, rule, P, Q, R, alpha);
  }
  return py::make_tuple(to_array(P), to_array(Q), to_array(R), to_array(alpha));
}

int64_t count_within(const Doubles & A, double G, double angle_eps)
{
  const int64_t n = A.size();
  py::gil_scoped_release release;
  return grasp3::count_within(A.data(), n, G, angle_eps);
}

// A stack of point sets (B, m, k): checked (k columns, lo <= m <= hi); returns m.
py::ssize_t check_sets(const py::array & a, py::ssize_t k, py::ssize_t lo, py::ssize_t hi,
  const char * name)
{
  if (a.ndim() != 3 || a.shape(2) != k || a.shape(1) < lo || a.shape(1) > hi) {
    throw std::invalid_argument(std::string(name) + " has the wrong shape");
  }
  return a.shape(1);
}

py::tuple hull_facets(const Doubles & W, double hull_tol, double tiny)
{
  const py::ssize_t B = W.shape(0), m = check_sets(W, 3, 3, 7, "W");
  const py::ssize_t P = m * (m - 1) * (m - 2) / 6;
  py::array_t<double> Z({B, P, py::ssize_t{3}}), off({B, P});
  py::array_t<bool> facet({B, P});
  {
    py::gil_scoped_release release;
    grasp3::hull_facets(W.data(), B, m, {hull_tol, tiny}, Z.mutable_data(),
      off.mutable_data(), reinterpret_cast<uint8_t *>(facet.mutable_data()));
  }
  return py::make_tuple(Z, off, facet);
}

py::array_t<double> hull_quality(const Doubles & W, double hull_tol, double tiny)
{
  const py::ssize_t B = W.shape(0), m = check_sets(W, 3, 3, 7, "W");
  py::array_t<double> out(B);
  {
    py::gil_scoped_release release;
    grasp3::hull_quality(W.data(), B, m, {hull_tol, tiny}, out.mutable_data());
  }
  return out;
}

py::array_t<double> force_bound(const Doubles & F, double hull_tol)
{
  const py::ssize_t B = F.shape(0), m = check_sets(F, 2, 2, 64, "F");
  py::array_t<double> out(B);
  {
    py::gil_scoped_release release;
    grasp3::force_bound(F.data(), B, m, hull_tol, out.mutable_data());
  }
  return out;
}

py::array_t<double> epsilon_bound(const Doubles & W, const Doubles & A, const Doubles & H,
  double hull_tol, double tiny)
{
  const py::ssize_t B = W.shape(0), m = check_sets(W, 3, 3, 7, "W");
  if (A.ndim() != 3 || A.shape(0) != B || A.shape(1) != m || A.shape(2) < 1 ||
    A.shape(2) > 2)
  {
    throw std::invalid_argument("A has the wrong shape");
  }
  const py::ssize_t d = A.shape(2);
  check_rows(H, B, d, "H");
  py::array_t<double> out(B);
  {
    py::gil_scoped_release release;
    grasp3::epsilon_bound(W.data(), A.data(), H.data(), B, m, d, {hull_tol, tiny},
      out.mutable_data());
  }
  return out;
}

grasp3::PartView part_view(const Doubles & A, const Doubles & T, const Doubles & N, double gx,
  double gy, double L, double cos_a, double sin_a)
{
  const py::ssize_t n = A.shape(0);
  check_rows(A, n, 2, "A");
  check_rows(T, n, 2, "T");
  check_rows(N, n, 2, "N");
  return {A.data(), T.data(), N.data(), n, gx, gy, L, cos_a, sin_a};
}

void check_pairs(const grasp3::PartView & part, const Ints & E1, const Ints & E2,
  const Doubles & S, py::ssize_t B)
{
  check_rows(E1, B, 0, "E1");
  check_rows(E2, B, 0, "E2");
  check_rows(S, B, 2, "S");
  for (py::ssize_t b = 0; b < B; ++b) {
    if (E1.data()[b] < 0 || E1.data()[b] >= part.n || E2.data()[b] < 0 ||
      E2.data()[b] >= part.n)
    {
      throw std::invalid_argument("an edge index is out of range");
    }
  }
}

py::tuple parallel_grasps(const Doubles & A, const Doubles & T, const Doubles & N, double gx,
  double gy, double L, double cos_a, double sin_a, const Ints & E1, const Ints & E2,
  const Doubles & S, bool epsilon, double hull_tol, double tiny)
{
  const grasp3::PartView part = part_view(A, T, N, gx, gy, L, cos_a, sin_a);
  const py::ssize_t B = E1.size();
  check_pairs(part, E1, E2, S, B);
  py::array_t<double> op(B), c1(B), d1(B), c2(B), d2(B), eps(B);
  {
    py::gil_scoped_release release;
    grasp3::parallel_grasps(part, E1.data(), E2.data(), S.data(), B, {hull_tol, tiny},
      op.mutable_data(), c1.mutable_data(), d1.mutable_data(), c2.mutable_data(),
      d2.mutable_data(), epsilon ? eps.mutable_data() : nullptr);
  }
  if (!epsilon) {
    std::fill(eps.mutable_data(), eps.mutable_data() + B, 0.0);
  }
  return py::make_tuple(op, c1, d1, c2, d2, eps);
}

py::array_t<double> parallel_bound(const Doubles & A, const Doubles & T, const Doubles & N,
  double gx, double gy, double L, double cos_a, double sin_a, const Ints & E1,
  const Ints & E2, const Doubles & S, const Doubles & H, double hull_tol, double tiny)
{
  const grasp3::PartView part = part_view(A, T, N, gx, gy, L, cos_a, sin_a);
  const py::ssize_t B = E1.size();
  check_pairs(part, E1, E2, S, B);
  check_rows(H, B, 2, "H");
  py::array_t<double> out(B);
  {
    py::gil_scoped_release release;
    grasp3::parallel_bound(part, E1.data(), E2.data(), S.data(), H.data(), B,
      {hull_tol, tiny}, out.mutable_data());
  }
  return out;
}

py::tuple chord_corners(const Doubles & S0, const Doubles & S1, const Ints & ea,
  const Ints & eb, double pad)
{
  const py::ssize_t n = S0.ndim() == 2 ? S0.shape(0) : -1, B = ea.size();
  check_rows(S0, n, 2, "S0");
  check_rows(S1, n, 2, "S1");
  check_rows(ea, B, 0, "ea");
  check_rows(eb, B, 0, "eb");
  for (py::ssize_t b = 0; b < B; ++b) {
    if (ea.data()[b] < 0 || ea.data()[b] >= n || eb.data()[b] < 0 || eb.data()[b] >= n) {
      throw std::invalid_argument("an edge index is out of range");
    }
  }
  py::array_t<double> Y({py::ssize_t{5}, B}), X({py::ssize_t{5}, B});
  std::vector<uint8_t> holds(B);
  {
    py::gil_scoped_release release;
    grasp3::chord_corners(S0.data(), S1.data(), ea.data(), eb.data(), B, pad,
      Y.mutable_data(), X.mutable_data(), holds.data());
  }
  return py::make_tuple(Y, X, to_bools(holds));
}

py::array_t<bool> chord_arcs(const Doubles & A,
  const py::array_t<bool, py::array::c_style | py::array::forcecast> & holds,
  const Doubles & centre, const Doubles & half, double pad)
{
  const py::ssize_t B = holds.size();
  check_rows(A, 5, B, "A");
  check_rows(holds, B, 0, "holds");
  check_rows(centre, B, 0, "centre");
  check_rows(half, B, 0, "half");
  std::vector<uint8_t> h(holds.data(), holds.data() + B), out(B);
  {
    py::gil_scoped_release release;
    grasp3::chord_arcs(A.data(), h.data(), centre.data(), half.data(), B, pad, out.data());
  }
  return to_bools(out);
}

py::tuple chain_lengths(const Doubles & d, const Doubles & width, const Doubles & ratio,
  const py::array_t<bool, py::array::c_style | py::array::forcecast> & failed, double tol,
  const Ints & budget)
{
  const py::ssize_t B = d.size();
  check_rows(d, B, 0, "d");
  check_rows(width, B, 0, "width");
  check_rows(ratio, B, 0, "ratio");
  check_rows(failed, B, 0, "failed");
  check_rows(budget, B, 0, "budget");
  grasp3::ChainCells out;
  {
    py::gil_scoped_release release;
    grasp3::chain_lengths(d.data(), width.data(), ratio.data(),
      reinterpret_cast<const uint8_t *>(failed.data()), tol, budget.data(), B, out);
  }
  return py::make_tuple(to_array(out.count), to_array(out.length), to_bools(out.capped),
    to_array(out.end));
}

py::tuple band_classes(
  const Doubles & A, const Doubles & A2, double g_lo, double g_hi, double eps, double top,
  bool first, bool final, const Ints & ptr, const Ints & members, const Doubles & ux,
  const Doubles & uy, const Doubles & slo, const Doubles & shi, double list_factor,
  double slab_tol, double quick_cross_min, int64_t p_start, int64_t max_rows)
{
  const py::ssize_t K = A.size(), n = members.size();
  check_rows(A2, 2 * K, 0, "A2");
  check_csr(ptr, members, K, n, "the classes");
  check_rows(ux, n, 0, "ux");
  check_rows(uy, n, 0, "uy");
  check_rows(slo, n, 0, "slo");
  check_rows(shi, n, 0, "shi");
  if (p_start < 0 || p_start > K) {
    throw std::invalid_argument("p_start is out of range");
  }
  const grasp3::ClassBand in{A.data(), A2.data(), K, g_lo, g_hi, eps, top, g_lo, g_hi, first,
    final, ptr.data(), members.data(), ux.data(), uy.data(), slo.data(), shi.data(),
    list_factor, slab_tol, quick_cross_min};
  grasp3::ClassBandOut out;
  int64_t next = 0;
  {
    py::gil_scoped_release release;
    next = grasp3::band_classes(in, p_start, max_rows, out);
  }
  return py::make_tuple(next, to_array(out.i), to_array(out.j), to_array(out.k),
    to_array(out.alpha), to_array(out.a), to_array(out.b), to_array(out.c),
    to_array(out.big_alpha), out.classes, out.expanded);
}
}  // namespace

PYBIND11_MODULE(_kernels, m)
{
  m.doc() = "The sweep's compiled kernels: the walk, its zones and the tie-break's product search.";

  py::class_<grasp3::Arrangement>(m, "Arrangement",
    "The arrangement's lines and the slabs, for the zone walks (sweep._Lines).")
  .def(py::init(&make_arrangement), py::arg("u"), py::arg("lo"), py::arg("hi"),
    py::arg("edge_class"), py::arg("span_lo"), py::arg("span_hi"), py::arg("w"),
    py::arg("c"), py::arg("cls"), py::arg("up_ptr"), py::arg("up_idx"), py::arg("on_ptr"),
    py::arg("on_idx"), py::arg("own_ptr"), py::arg("own_idx"), py::arg("t_eps"))
  .def("__len__", &grasp3::Arrangement::lines)
  .def("zone", [](grasp3::Arrangement & arr, int64_t l, bool walk_on) {
      if (l < 0 || l >= arr.lines()) {
        throw std::out_of_range("no such line");
      }
      grasp3::Zone z;
      arr.zone(l, walk_on, z);
      py::array_t<int64_t> seq(z.seq.size()), start(z.start.size());
      std::copy(z.seq.begin(), z.seq.end(), seq.mutable_data());
      std::copy(z.start.begin(), z.start.end(), start.mutable_data());
      return py::make_tuple(seq, start, z.groups);
    }, py::arg("line"), py::arg("walk_on"),
    "One zone walk: (events, start sites, crossing groups).");

  py::class_<grasp3::Walk>(m, "Walk", "The sweep's walk with the amortised threshold test.")
  .def(py::init(&make_walk), py::arg("keys"), py::arg("A"), py::arg("top"), py::arg("low"),
    py::arg("gap_eps"))
  .def("rows", [](grasp3::Walk & w, const Ints & seq, const Ints & nlive, const Ints & sptr,
    const Ints & sidx, int64_t n) {walk_zone_rows(w, seq, nlive, sptr, sidx, n);},
    py::arg("seq"), py::arg("nlive"), py::arg("sptr"), py::arg("sidx"), py::arg("n"),
    "Walk rows of zones made elsewhere (sweep._Zones).")
  .def("lines", [](grasp3::Walk & w, grasp3::Arrangement & arr, int64_t rows) {
      int64_t cells = 0, events = 0;
      {
        py::gil_scoped_release release;
        w.lines(arr, rows, cells, events);
      }
      return py::make_tuple(cells, events);
    }, py::arg("arrangement"), py::arg("rows"),
    "Walk every zone of the arrangement; returns (cells, events).")
  .def_property_readonly("passed", &grasp3::Walk::passed)
  .def_property_readonly("failed", &grasp3::Walk::failed)
  .def_property_readonly("best", &best_of, "(alpha_star, (e1, e2, e3)) or None.");

  py::class_<ClearanceGrid>(m, "ClearanceGrid",
    "An edge grid (grippers._index.EdgeGrid) for the clearance query.")
  .def(py::init<const Doubles &, const Doubles &, const Doubles &, const Doubles &,
    const Ints &, const Ints &, double, double, double, int64_t, int64_t, double, double>(),
    py::arg("P"), py::arg("Q"), py::arg("lo"), py::arg("hi"), py::arg("edges"),
    py::arg("start"), py::arg("ox"), py::arg("oy"), py::arg("cell"), py::arg("nx"),
    py::arg("ny"), py::arg("pad"), py::arg("tiny"))
  .def("near_clearance", &ClearanceGrid::query, py::arg("S0"), py::arg("S1"),
    py::arg("cap"), py::arg("skip"), py::arg("crossings"),
    "Smallest separation from the edges near each segment, capped; returns (sep, witness, "
    "work, crossing segments, crossing edges).")
  .def("all_edges", &ClearanceGrid::direct, py::arg("S0"), py::arg("S1"), py::arg("cap"),
    py::arg("skip"), py::arg("crossings"),
    "Smallest separation from every edge of a small part, capped (grippers._index._all_edges); "
    "returns (sep, witness, work, crossing segments, crossing edges).")
  .def("clearance_stage", &ClearanceGrid::stage, py::arg("S0"), py::arg("S1"), py::arg("cap"),
    py::arg("skip"), py::arg("t"), py::arg("m_prev"), py::arg("lip"), py::arg("R"),
    py::arg("strict"), py::arg("point_tips"), py::arg("kind"), py::arg("v"), py::arg("base"),
    py::arg("q1"), py::arg("q2"), py::arg("opmax"), py::arg("E1"), py::arg("E2"), py::arg("open_hi"),
    py::arg("point_tip_clear"), py::arg("factors"), py::arg("direct"), py::arg("a0"),
    py::arg("a1"), py::arg("lip_c"), py::arg("turn"), py::arg("slack"),
    "One stage of parallel_jaw.parallel_clearance for one rule: (sep, margin, excluded, "
    "work).")
  .def("region_clear", &ClearanceGrid::region, py::arg("V"), py::arg("orient"), py::arg("S0"),
    py::arg("S1"), py::arg("reach"), py::arg("skip"), py::arg("R"), py::arg("strict"),
    py::arg("direct"), "Whether every edge near each convex polygon (but the skipped) keeps "
    "off it (grippers._index.region_clear).");

  m.def("corners_blocked", &corners_blocked, py::arg("v"), py::arg("base"), py::arg("q2"),
    py::arg("E0"), py::arg("E1"), py::arg("opmax"), py::arg("kind"), py::arg("open_hi"),
    "parallel_jaw._Corners.blocked: whether every chord or sweep of each box crosses its edge.");
  m.def("chain_blocks", &chain_blocks, py::arg("V"), py::arg("v"), py::arg("anchor"),
    py::arg("ok"), py::arg("factors"), py::arg("half_open"),
    "parallel_jaw._chain_blocks: whether every corner line of each box crosses its cut chain.");
  m.def("hull_facets", &hull_facets, py::arg("W"), py::arg("hull_tol"), py::arg("tiny"),
    "geometry.wrenches.hull_facets_many of point sets (B, m <= 7, 3): (normals, offsets, "
    "facet).");
  m.def("hull_quality", &hull_quality, py::arg("W"), py::arg("hull_tol"), py::arg("tiny"),
    "geometry.wrenches.hull_quality_many of point sets (B, m <= 7, 3).");
  m.def("force_bound", &force_bound, py::arg("F"), py::arg("hull_tol"),
    "grippers._bounds.force_bound of force sets (B, m, 2).");
  m.def("epsilon_bound", &epsilon_bound, py::arg("W"), py::arg("A"), py::arg("H"),
    py::arg("hull_tol"), py::arg("tiny"),
    "grippers._bounds.epsilon_bound of wrenches (B, m <= 7, 3), slopes (B, m, d <= 2) and "
    "half-widths (B, d).");
  m.def("parallel_grasps", &parallel_grasps, py::arg("A"), py::arg("T"), py::arg("N"),
    py::arg("gx"), py::arg("gy"), py::arg("L"), py::arg("cos_a"), py::arg("sin_a"),
    py::arg("E1"), py::arg("E2"), py::arg("S"), py::arg("epsilon"), py::arg("hull_tol"),
    py::arg("tiny"),
    "parallel_jaw.parallel_cheap's geometry: (opening, |n1 x d|, n1 . d, |n2 x d|, -n2 . d, "
    "epsilon) of grasps of edge pairs at positions S (B, 2); epsilon 0 unless asked.");
  m.def("parallel_bound", &parallel_bound, py::arg("A"), py::arg("T"), py::arg("N"),
    py::arg("gx"), py::arg("gy"), py::arg("L"), py::arg("cos_a"), py::arg("sin_a"),
    py::arg("E1"), py::arg("E2"), py::arg("S"), py::arg("H"), py::arg("hull_tol"),
    py::arg("tiny"),
    "parallel_jaw.parallel_bound: epsilon's upper bound over boxes S +- H of edge pairs.");
  m.def("chord_corners", &chord_corners, py::arg("S0"), py::arg("S1"), py::arg("ea"),
    py::arg("eb"), py::arg("pad"),
    "_part.chord_directions_meet before its angles: (Y, X) of atan2's five arguments per "
    "pair (5, B) and whether the chords' parallelogram holds the origin.");
  m.def("chord_arcs", &chord_arcs, py::arg("A"), py::arg("holds"), py::arg("centre"),
    py::arg("half"), py::arg("pad"),
    "_part.chord_directions_meet after its angles A (5, B): whether each pair's chord "
    "directions meet its arc.");
  m.def("chain_lengths", &chain_lengths, py::arg("d"), py::arg("width"), py::arg("ratio"),
    py::arg("failed"), py::arg("tol"), py::arg("budget"),
    "grippers._intervals._chain_lengths: (count, lengths, capped, ends) of every grasp's "
    "chain of cells.");
  m.def("pair_thresholds", &pair_thresholds, py::arg("A"), py::arg("top"), py::arg("low"),
    "The threshold heap's values in the order it yields them.");
  m.def("list_thirds", &list_thirds, py::arg("A"), py::arg("ux"), py::arg("uy"),
    py::arg("lo"), py::arg("hi"), py::arg("p"), py::arg("q"), py::arg("start"),
    py::arg("count"), py::arg("corner"), py::arg("premise"), py::arg("angle_eps"),
    py::arg("slab_tol"), py::arg("quick_cross_min"),
    "Expand runs of thirds, drop what the corner test drops; returns (p, q, r, alpha_max).");
  m.def("count_within", &count_within, py::arg("A"), py::arg("G"), py::arg("angle_eps"),
    "Count the triples of sorted angles A whose normal gaps are all at most G + angle_eps.");
  m.def("band_classes", &band_classes, py::arg("A"), py::arg("A2"), py::arg("g_lo"),
    py::arg("g_hi"), py::arg("eps"), py::arg("top"), py::arg("first"), py::arg("final"),
    py::arg("ptr"), py::arg("members"), py::arg("ux"), py::arg("uy"), py::arg("slo"),
    py::arg("shi"), py::arg("list_factor"), py::arg("slab_tol"), py::arg("quick_cross_min"),
    py::arg("p_start"), py::arg("max_rows"),
    "List a sub-band's class triples: small products expanded and corner-tested, large ones "
    "returned; (next p, i, j, k, alpha, a, b, c, alpha of a b c, class triples, expanded).");
  m.def("search_product", &search_product, py::arg("vp"), py::arg("wp"), py::arg("kp"),
    py::arg("capp"), py::arg("vq"), py::arg("wq"), py::arg("kq"), py::arg("capq"),
    py::arg("vw"), py::arg("ww"), py::arg("kw"), py::arg("capw"), py::arg("floor"),
    py::arg("r_max"), py::arg("list_max"), py::arg("rtol"),
    "Search one class product for its most robust pairs (ties._Product); returns (lo, pairs "
    "of p, pairs of q, radius tests).");
}
