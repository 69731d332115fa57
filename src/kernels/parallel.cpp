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

#include "parallel.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace grasp3
{

namespace
{

// grippers._part.cone_forces of unit normal (nx, ny): F[2 * j + xy] for cone edge j
void cone_forces(const PartView & part, double nx, double ny, double * F)
{
  const double c = part.cos_a, s = part.sin_a;
  const double px = -ny, py = nx;
  F[0] = c * nx + s * px;
  F[1] = c * ny + s * py;
  F[2] = c * nx - s * px;
  F[3] = c * ny - s * py;
}

// The two contacts of grasp b (A + s T), their normals, and the four cone-edge wrenches
// W (4, 3) of grippers._part.wrenches_many; F (4, 2) the forces
void grasp_wrenches(const PartView & part, int64_t e1, int64_t e2, double s1, double s2,
  double * p, double * W, double * F)
{
  const int64_t e[2] = {e1, e2};
  const double s[2] = {s1, s2};
  for (int k = 0; k < 2; ++k) {
    p[2 * k] = part.A[2 * e[k]] + s[k] * part.T[2 * e[k]];
    p[2 * k + 1] = part.A[2 * e[k] + 1] + s[k] * part.T[2 * e[k] + 1];
    cone_forces(part, part.N[2 * e[k]], part.N[2 * e[k] + 1], F + 4 * k);
    const double rx = p[2 * k] - part.gx, ry = p[2 * k + 1] - part.gy;
    for (int j = 0; j < 2; ++j) {
      const double fx = F[4 * k + 2 * j], fy = F[4 * k + 2 * j + 1];
      double * w = W + 3 * (2 * k + j);
      w[0] = fx;
      w[1] = fy;
      w[2] = (rx * fy - ry * fx) / part.L;
    }
  }
}

// numpy's float remainder (npy_divmod's modulus: the sign of the divisor)
double np_remainder(double a, double b)
{
  double mod = std::fmod(a, b);
  if (!b) {
    return mod;
  }
  if (mod) {
    if ((b < 0) != (mod < 0)) {
      mod += b;
    }
  } else {
    mod = std::copysign(0.0, b);
  }
  return mod;
}

// grippers._part._wrap_angle: (x + pi) % (2 pi) - pi
double wrap_angle(double x)
{
  const double pi = 3.141592653589793;
  return np_remainder(x + pi, 2 * pi) - pi;
}

double nan_min(double a, double b) {return (std::isnan(a) || std::isnan(b)) ? NAN : std::min(a, b);}
double nan_max(double a, double b) {return (std::isnan(a) || std::isnan(b)) ? NAN : std::max(a, b);}

}  // namespace

void chord_corners(const double * S0, const double * S1, const int64_t * ea,
  const int64_t * eb, int64_t B, double pad, double * Y, double * X, uint8_t * holds)
{
  for (int64_t b = 0; b < B; ++b) {
    const double * a0 = S0 + 2 * ea[b];
    const double * a1 = S1 + 2 * ea[b];
    const double * b0 = S0 + 2 * eb[b];
    const double * b1 = S1 + 2 * eb[b];
    double C[2], hA[2], hB[2];
    for (int j = 0; j < 2; ++j) {
      C[j] = 0.5 * (b0[j] + b1[j]) - 0.5 * (a0[j] + a1[j]);
      hA[j] = 0.5 * (b1[j] - b0[j]);
      hB[j] = -0.5 * (a1[j] - a0[j]);
    }
    Y[b] = C[1];
    X[b] = C[0];
    int k = 1;
    for (const double sa : {-1.0, 1.0}) {
      for (const double sb : {-1.0, 1.0}) {
        X[k * B + b] = C[0] + sa * hA[0] + sb * hB[0];
        Y[k * B + b] = C[1] + sa * hA[1] + sb * hB[1];
        ++k;
      }
    }
    const double det = hA[0] * hB[1] - hA[1] * hB[0];
    const double safe = det != 0 ? det : 1.0;
    const double alpha = -(C[0] * hB[1] - C[1] * hB[0]) / safe;
    const double beta = -(hA[0] * C[1] - hA[1] * C[0]) / safe;
    const double slack = 1.0 + pad;
    holds[b] = det == 0 || (std::fabs(alpha) <= slack && std::fabs(beta) <= slack);
  }
}

void chord_arcs(const double * A, const uint8_t * holds, const double * centre,
  const double * half, int64_t B, double pad, uint8_t * out)
{
  for (int64_t b = 0; b < B; ++b) {
    const double ref = A[b];
    double lo = 0, hi = 0;
    for (int k = 1; k <= 4; ++k) {
      const double rel = wrap_angle(A[k * B + b] - ref);
      lo = k == 1 ? rel : nan_min(lo, rel);
      hi = k == 1 ? rel : nan_max(hi, rel);
    }
    const double mid = ref + 0.5 * (lo + hi), width = 0.5 * (hi - lo);
    const double gap = std::fabs(wrap_angle(centre[b] - mid));
    out[b] = holds[b] || gap < half[b] + width + pad;
  }
}

void parallel_grasps(const PartView & part, const int64_t * E1, const int64_t * E2,
  const double * S, int64_t B, const HullTolerances & tol, double * op, double * cross1,
  double * dot1, double * cross2, double * dot2, double * eps)
{
  std::vector<double> W(eps ? 12 * B : 0);
  for (int64_t b = 0; b < B; ++b) {
    double p[4], F[8];
    double w[12];
    grasp_wrenches(part, E1[b], E2[b], S[2 * b], S[2 * b + 1], p, w, F);
    if (eps) {
      std::copy(w, w + 12, W.begin() + 12 * b);
    }
    const double vx = p[2] - p[0], vy = p[3] - p[1];
    const double o = std::hypot(vx, vy);
    const double safe = o > 0 ? o : 1.0;
    const double dx = vx / safe, dy = vy / safe;
    const double * n1 = part.N + 2 * E1[b];
    const double * n2 = part.N + 2 * E2[b];
    op[b] = o;
    cross1[b] = std::fabs(n1[0] * dy - n1[1] * dx);
    dot1[b] = n1[0] * dx + n1[1] * dy;
    cross2[b] = std::fabs(n2[0] * dy - n2[1] * dx);
    dot2[b] = -(n2[0] * dx + n2[1] * dy);
  }
  if (eps) {
    hull_quality(W.data(), B, 4, tol, eps);
  }
}

void parallel_bound(const PartView & part, const int64_t * E1, const int64_t * E2,
  const double * S, const double * H, int64_t B, const HullTolerances & tol, double * out)
{
  std::vector<double> W(12 * B), slopes(8 * B), F(8 * B), forces(B);
  for (int64_t b = 0; b < B; ++b) {
    double p[4];
    grasp_wrenches(part, E1[b], E2[b], S[2 * b], S[2 * b + 1], p, &W[12 * b], &F[8 * b]);
    // torque_slopes: contact k moves along its edge's T with parameter k only
    const int64_t e[2] = {E1[b], E2[b]};
    for (int k = 0; k < 2; ++k) {
      for (int j = 0; j < 2; ++j) {
        const double fx = F[8 * b + 4 * k + 2 * j], fy = F[8 * b + 4 * k + 2 * j + 1];
        for (int q = 0; q < 2; ++q) {
          const double dx = q == k ? part.T[2 * e[k]] : 0.0;
          const double dy = q == k ? part.T[2 * e[k] + 1] : 0.0;
          slopes[8 * b + 2 * (2 * k + j) + q] = (dx * fy - dy * fx) / part.L;
        }
      }
    }
  }
  epsilon_bound(W.data(), slopes.data(), H, B, 4, 2, tol, out);
  force_bound(F.data(), B, 4, tol.hull_tol, forces.data());
  for (int64_t b = 0; b < B; ++b) {
    out[b] = (std::isnan(out[b]) || std::isnan(forces[b])) ? NAN : std::min(out[b], forces[b]);
  }
}

}  // namespace grasp3
