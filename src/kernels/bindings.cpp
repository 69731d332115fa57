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

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "band.hpp"
#include "threshold_heap.hpp"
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

py::tuple band_values(
  const Doubles & A, const Doubles & A2, const Ints & order, const Doubles & u,
  const Doubles & mid, const Doubles & h, double g_lo, double g_hi, double eps, double top,
  double slab_tol, double rho_tie, double margin, double r_margin, double alpha_sure,
  bool emit, int64_t p_start, py::array_t<double, py::array::c_style> state,
  py::array_t<int64_t, py::array::c_style> out)
{
  const py::ssize_t n = A.size(), m = h.size();
  check_rows(A2, 2 * n, 0, "A2");
  check_rows(order, n, 0, "order");
  check_sites(order, m, "order");
  check_rows(u, m, 2, "u");
  check_rows(mid, m, 0, "mid");
  check_rows(state, 4, 0, "state");
  if (out.ndim() != 2 || out.shape(1) != 3) {
    throw std::invalid_argument("out must have 3 columns");
  }
  if (p_start < 0 || p_start > n) {
    throw std::invalid_argument("p_start is out of range");
  }
  grasp3::BandInput in{A.data(), A2.data(), order.data(), u.data(), mid.data(), h.data(), n,
    g_lo, g_hi, eps, top, slab_tol, rho_tie, margin, r_margin};
  double * s = state.mutable_data();
  int64_t * o = out.mutable_data();
  const int64_t cap = out.shape(0);
  int64_t count = 0, next = 0;
  {
    py::gil_scoped_release release;
    next = grasp3::band_values(in, alpha_sure, emit, p_start, s, o, cap, &count);
  }
  return py::make_tuple(next, count);
}
}  // namespace

PYBIND11_MODULE(_kernels, m)
{
  m.doc() = "The sweep's compiled kernels: the walk, its zones and the tie-break's band.";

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

  m.def("pair_thresholds", &pair_thresholds, py::arg("A"), py::arg("top"), py::arg("low"),
    "The threshold heap's values in the order it yields them.");
  m.def("band_values", &band_values, py::arg("A"), py::arg("A2"), py::arg("order"),
    py::arg("u"), py::arg("mid"), py::arg("h"), py::arg("g_lo"), py::arg("g_hi"),
    py::arg("eps"), py::arg("top"), py::arg("slab_tol"), py::arg("rho_tie"),
    py::arg("margin"), py::arg("r_margin"), py::arg("alpha_sure"), py::arg("emit"),
    py::arg("p_start"), py::arg("state").noconvert(), py::arg("out").noconvert(),
    "Value the band's triples; returns (next p, number written).");
  m.attr("B_ALPHA_ALL") = grasp3::kBandAlphaAll;
  m.attr("B_ALPHA_SURE") = grasp3::kBandAlphaSure;
  m.attr("B_NEAR") = grasp3::kBandNear;
  m.attr("B_R_STAR") = grasp3::kBandRStar;
}
