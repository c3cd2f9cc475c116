// Copyright (c) 2026 The Developable_approximation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The weight of eq. 2, w(d) = exp(-(acos(d) / (omega sigma))^2) for the cosine d = n_f . n_g of a
// face of the neighbourhood, evaluated by a polynomial in d instead of acos and exp.

#ifndef CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_CONE_WEIGHT_H
#define CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_CONE_WEIGHT_H

#include <CGAL/number_type_config.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Polygon_mesh_processing {
namespace internal {
namespace Developable_approximation {

// Every face of a neighbourhood passed the cone test, so d lies in [cos omega, 1], where w is
// smooth: acos(d)^2 is analytic at d = 1 (it is 2(1-d) + (1-d)^2/3 + ...), and exp of it too.
// The constructor interpolates w at Chebyshev points of that interval and keeps the interpolant
// only if it matches the exact formula to `tolerance` at many points of the interval; otherwise
// (cones of nearly 180 degrees, tiny sigma) it evaluates the formula itself. acos and exp took
// 50-60 % of the neighbourhood collection; with the polynomial (a few multiply-adds) a whole run
// is 1.75x (bunny_small) to 2.3x (bunny) faster (sequential, 2026-12-16). The
// tolerance is about what the formula itself carries on narrow cones, where w changes by ~1e-13
// when d changes by one rounding unit, and far below what moves a fitted normal.
class Cone_weight
{
public:
  static constexpr double tolerance = 1e-12;
  static constexpr int max_degree = 16;

  Cone_weight(double cone_angle, double falloff)
    : m_inverse_scale(1. / (cone_angle * falloff))
  {
    const double low = std::cos((std::min)(cone_angle, CGAL_PI));
    m_center = 0.5 * (1. + low);
    m_inverse_half_width = low < 1. ? 2. / (1. - low) : 0.;
    if(!(m_inverse_half_width > 0) || !std::isfinite(m_inverse_half_width))
      return; // a cone too narrow to tell cosines apart: exact formula
    for(int degree = 4; degree <= max_degree; degree += 2)
      if(interpolate(degree, low))
      {
        m_degree = degree;
        return;
      }
  }

  double operator()(double d) const
  {
    if(m_degree < 0)
      return exact(d);
    const double t = (d - m_center) * m_inverse_half_width;
    double w = m_coefficients[m_degree];
    for(int k = m_degree - 1; k >= 0; --k)
      w = w * t + m_coefficients[k];
    return w;
  }

  // Calls visit(weight) with a function object that computes operator()(d) with the same
  // arithmetic (so the same figures), but with the degree fixed at compile time: the Horner steps
  // are unrolled, so a loop over faces that calls it vectorises and pipelines, where a loop over
  // a run-time degree makes each face wait on its own chain of multiply-adds.
  template <typename Visit>
  void with_fixed_degree(const Visit& visit) const
  {
    switch(m_degree)
    {
    case 4: visit(Fixed_degree<4>(*this)); break;
    case 6: visit(Fixed_degree<6>(*this)); break;
    case 8: visit(Fixed_degree<8>(*this)); break;
    case 10: visit(Fixed_degree<10>(*this)); break;
    case 12: visit(Fixed_degree<12>(*this)); break;
    case 14: visit(Fixed_degree<14>(*this)); break;
    case 16: visit(Fixed_degree<16>(*this)); break;
    default: visit(Exact(*this)); break;
    }
  }

  double exact(double d) const
  {
    const double angle = std::acos((std::max)(-1., (std::min)(1., d)));
    const double s = angle * m_inverse_scale;
    return std::exp(-s * s);
  }

  // The degree of the polynomial in use (even, 4 to max_degree), or -1 for the exact formula.
  int degree() const { return m_degree; }

private:
  template <int Degree>
  struct Fixed_degree
  {
    explicit Fixed_degree(const Cone_weight& w)
      : center(w.m_center), inverse_half_width(w.m_inverse_half_width)
    {
      std::copy(w.m_coefficients.begin(), w.m_coefficients.begin() + Degree + 1, coefficients.begin());
    }
    double operator()(double d) const
    {
      const double t = (d - center) * inverse_half_width;
      double w = coefficients[Degree];
      for(int k = Degree - 1; k >= 0; --k)
        w = w * t + coefficients[k];
      return w;
    }
    double center, inverse_half_width;
    std::array<double, Degree + 1> coefficients;
  };

  struct Exact
  {
    explicit Exact(const Cone_weight& w) : weight(w) {}
    double operator()(double d) const { return weight.exact(d); }
    const Cone_weight& weight;
  };

  // Chebyshev interpolation of the given degree on [low, 1], turned into monomial coefficients in
  // t in [-1, 1] (well conditioned at these degrees since the Chebyshev coefficients decay fast);
  // returns whether it meets the tolerance.
  bool interpolate(int degree, double low)
  {
    const int n = degree + 1;
    std::array<double, max_degree + 1> values{}, chebyshev{};
    for(int j = 0; j < n; ++j)
      values[j] = exact(m_center + std::cos(CGAL_PI * (j + 0.5) / n) / m_inverse_half_width);
    for(int k = 0; k < n; ++k)
    {
      double sum = 0;
      for(int j = 0; j < n; ++j)
        sum += values[j] * std::cos(CGAL_PI * k * (j + 0.5) / n);
      chebyshev[k] = (k == 0 ? 1. : 2.) * sum / n;
    }
    // T_k as monomials, by T_{k+1} = 2t T_k - T_{k-1}.
    std::array<double, max_degree + 1> previous{}, current{}, next{};
    m_coefficients.fill(0.);
    previous[0] = 1.;               // T_0
    current[1] = 1.;                // T_1
    m_coefficients[0] = chebyshev[0];
    for(int i = 0; i <= 1; ++i)
      m_coefficients[i] += chebyshev[1] * current[i];
    for(int k = 2; k < n; ++k)
    {
      next.fill(0.);
      for(int i = 0; i < k; ++i)
        next[i + 1] += 2. * current[i];
      for(int i = 0; i <= k - 2; ++i)
        next[i] -= previous[i];
      for(int i = 0; i <= k; ++i)
        m_coefficients[i] += chebyshev[k] * next[i];
      previous = current;
      current = next;
    }
    m_degree = degree;
    const int checks = 512; // with a margin of 4 on the tolerance for the points in between
    bool ok = true;
    for(int j = 0; j <= checks && ok; ++j)
    {
      const double d = low + (1. - low) * double(j) / checks;
      ok = std::abs((*this)(d) - exact(d)) <= 0.25 * tolerance;
    }
    m_degree = -1;
    return ok;
  }

  double m_inverse_scale;
  double m_center = 1;
  double m_inverse_half_width = 0;
  int m_degree = -1;
  std::array<double, max_degree + 1> m_coefficients{};
};

} // namespace Developable_approximation
} // namespace internal
} // namespace Polygon_mesh_processing
} // namespace CGAL

#endif // CGAL_POLYGON_MESH_PROCESSING_INTERNAL_DEVELOPABLE_APPROXIMATION_CONE_WEIGHT_H
