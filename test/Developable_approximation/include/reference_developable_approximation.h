// A straightforward, test-only implementation of the paper's formulas: the oracle that the
// optimised package is measured against. Nothing here is fast or clever on purpose: every
// neighbourhood is a plain breadth-first search over an explicit face-to-face adjacency, stored
// as a list; weights use acos and exp; the system is assembled from its definition.
//
// It works on a soup (points, triangles) in the order of vertices(tmesh) and faces(tmesh), and
// applies the same normalisation as the package (centroid at the origin, farthest vertex at 0.5).
#ifndef DEVELOPABLE_REFERENCE_IMPLEMENTATION_H
#define DEVELOPABLE_REFERENCE_IMPLEMENTATION_H

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <deque>
#include <set>
#include <vector>

namespace developable_reference {

typedef Eigen::Vector3d Vec;
typedef std::array<int, 3> Tri;

struct Parameters
{
  int iterations = 100;
  double omega_min = 2.5, omega_start = 25, decay = 0.95; // degrees
  double radius = 0.1, sigma = 2, lambda_pos = 1e-3, lambda_fair = 1e-5;
  bool shared_vertex = true; // adjacency of the search: faces sharing a vertex, else an edge
};

inline double cone_angle(const Parameters& p, int k) // radians, eq. 3
{
  return std::max(p.omega_start * std::pow(p.decay, double(k)), p.omega_min) * (M_PI / 180.);
}

struct Faces_geometry
{
  std::vector<Vec> normals, barycenters;
  std::vector<double> areas;
};

inline Faces_geometry geometry(const std::vector<Vec>& x, const std::vector<Tri>& faces)
{
  Faces_geometry g;
  for(const Tri& t : faces)
  {
    const Vec c = (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]);
    g.normals.push_back(c.norm() > 0 ? Vec(c.normalized()) : Vec(Vec::Zero()));
    g.barycenters.push_back((x[t[0]] + x[t[1]] + x[t[2]]) / 3.);
    g.areas.push_back(0.5 * c.norm());
  }
  return g;
}

// adjacency[f]: the faces that share a vertex (or an edge) with f.
inline std::vector<std::vector<int>> face_adjacency(const std::vector<Tri>& faces, std::size_t nv, bool shared_vertex)
{
  std::vector<std::set<int>> around(nv);
  for(int f = 0; f < int(faces.size()); ++f)
    for(int v : faces[f])
      around[v].insert(f);
  std::vector<std::vector<int>> adjacency(faces.size());
  for(int f = 0; f < int(faces.size()); ++f)
  {
    std::set<int> neighbors;
    for(int v : faces[f])
      for(int g : around[v])
      {
        if(g == f)
          continue;
        int shared = 0;
        for(int a : faces[f])
          for(int b : faces[g])
            shared += a == b;
        if(shared_vertex || shared == 2)
          neighbors.insert(g);
      }
    adjacency[f].assign(neighbors.begin(), neighbors.end());
  }
  return adjacency;
}

// N_f of eq. 1, sorted.
inline std::vector<int> neighborhood(int f, const Faces_geometry& g, const std::vector<std::vector<int>>& adjacency,
                                     double radius, double omega)
{
  std::vector<char> visited(g.normals.size(), 0);
  std::vector<int> found;
  std::deque<int> queue{ f };
  visited[f] = 1;
  while(!queue.empty())
  {
    const int h = queue.front();
    queue.pop_front();
    found.push_back(h);
    for(int k : adjacency[h])
    {
      if(visited[k])
        continue;
      visited[k] = 1;
      if((g.barycenters[k] - g.barycenters[f]).norm() <= radius && g.normals[k].norm() > 0 &&
         std::acos(std::min(1., g.normals[f].dot(g.normals[k]))) <= omega)
        queue.push_back(k);
    }
  }
  std::sort(found.begin(), found.end());
  return found;
}

// n'_f: n_f projected onto the plane of the two largest eigenvectors of sum w n n^T (eq. 2).
inline Vec target_normal(int f, const std::vector<int>& n_f, const Faces_geometry& g, double omega, double sigma)
{
  const Vec& n = g.normals[f];
  if(n.norm() == 0)
    return n;
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  for(int h : n_f)
  {
    const double angle = std::acos(std::min(1., n.dot(g.normals[h])));
    a += std::exp(-std::pow(angle / (omega * sigma), 2)) * g.normals[h] * g.normals[h].transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(a);
  const Vec e = eigen.eigenvectors().col(0);
  const Vec p = n - n.dot(e) * e;
  return p.norm() > 1e-12 ? Vec(p.normalized()) : n;
}

inline double cotangent(const Vec& corner, const Vec& a, const Vec& b) // clamped as CGAL does
{
  const double c = std::clamp((a - corner).dot(b - corner) / (a - corner).norm() / (b - corner).norm(), -0.999, 0.999);
  return c / std::sqrt(1 - c * c);
}

// Algorithm 1 in the normalised frame; returns the points mapped back to the input frame.
inline std::vector<Vec> run(std::vector<Vec> x, const std::vector<Tri>& faces, const std::vector<char>& constrained,
                            const Parameters& p)
{
  const int nv = int(x.size());
  Vec center = Vec::Zero();
  for(const Vec& q : x)
    center += q;
  center /= nv;
  double farthest = 0;
  for(const Vec& q : x)
    farthest = std::max(farthest, (q - center).norm());
  const double scale = 0.5 / farthest;
  for(Vec& q : x)
    q = (q - center) * scale;

  // L (cotangent), M (barycentric lumped mass), A = L + lambda_pos M + lambda_fair L^T L, all of
  // the input mesh.
  typedef Eigen::SparseMatrix<double> Sparse;
  std::vector<Eigen::Triplet<double>> entries;
  std::vector<double> mass(nv, 0.);
  std::vector<std::array<double, 3>> w(faces.size()); // w[f][k]: half cotangent of the edge opposite corner k
  for(std::size_t f = 0; f < faces.size(); ++f)
  {
    const Tri& t = faces[f];
    for(int k = 0; k < 3; ++k)
    {
      const int a = t[k], i = t[(k + 1) % 3], j = t[(k + 2) % 3];
      w[f][k] = 0.5 * cotangent(x[a], x[i], x[j]);
      entries.emplace_back(i, i, w[f][k]);
      entries.emplace_back(j, j, w[f][k]);
      entries.emplace_back(i, j, -w[f][k]);
      entries.emplace_back(j, i, -w[f][k]);
    }
    const double area = 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm();
    for(int v : t)
      mass[v] += area / 3;
  }
  Sparse L(nv, nv), M(nv, nv);
  L.setFromTriplets(entries.begin(), entries.end());
  for(int v = 0; v < nv; ++v)
    M.insert(v, v) = mass[v];
  const Sparse A = L + p.lambda_pos * M + p.lambda_fair * Sparse(L.transpose() * L);

  std::vector<int> unknown(nv, -1), free_vertices;
  for(int v = 0; v < nv; ++v)
    if(!constrained[v])
    {
      unknown[v] = int(free_vertices.size());
      free_vertices.push_back(v);
    }
  const int n = int(free_vertices.size());
  std::vector<Eigen::Triplet<double>> free_entries;
  for(int c = 0; c < A.outerSize(); ++c)
    for(Sparse::InnerIterator it(A, c); it; ++it)
      if(unknown[it.row()] >= 0 && unknown[it.col()] >= 0)
        free_entries.emplace_back(unknown[it.row()], unknown[it.col()], it.value());
  Sparse A_free(n, n);
  A_free.setFromTriplets(free_entries.begin(), free_entries.end());
  Eigen::SimplicialLDLT<Sparse> solver(A_free);

  const std::vector<std::vector<int>> adjacency = face_adjacency(faces, nv, p.shared_vertex);
  for(int k = 0; k < p.iterations; ++k)
  {
    const double omega = cone_angle(p, k);
    const Faces_geometry g = geometry(x, faces);
    // B: the divergence of the rotated, cotangent-weighted edges; constrained columns moved over.
    Eigen::MatrixXd b = Eigen::MatrixXd::Zero(nv, 3);
    for(std::size_t f = 0; f < faces.size(); ++f)
    {
      const Vec target = target_normal(int(f), neighborhood(int(f), g, adjacency, p.radius, omega), g, omega, p.sigma);
      const Eigen::Matrix3d R = g.normals[f].norm() > 0
                                  ? Eigen::Quaterniond::FromTwoVectors(g.normals[f], target).toRotationMatrix()
                                  : Eigen::Matrix3d::Identity();
      const Tri& t = faces[f];
      for(int e = 0; e < 3; ++e)
      {
        const int i = t[(e + 1) % 3], j = t[(e + 2) % 3];
        const Vec r = w[f][e] * (R * (x[i] - x[j]));
        b.row(i) += r.transpose();
        b.row(j) -= r.transpose();
      }
    }
    Eigen::MatrixXd rhs(n, 3), current(nv, 3);
    for(int v = 0; v < nv; ++v)
      current.row(v) = x[v].transpose();
    const Eigen::MatrixXd anchored = b + p.lambda_pos * (M * current);
    Eigen::MatrixXd constrained_part = Eigen::MatrixXd::Zero(nv, 3);
    for(int c = 0; c < A.outerSize(); ++c)
      for(Sparse::InnerIterator it(A, c); it; ++it)
        if(unknown[it.col()] < 0)
          constrained_part.row(it.row()) += it.value() * current.row(it.col());
    for(int r = 0; r < n; ++r)
      rhs.row(r) = anchored.row(free_vertices[r]) - constrained_part.row(free_vertices[r]);
    const Eigen::MatrixXd solution = solver.solve(rhs);
    for(int r = 0; r < n; ++r)
      x[free_vertices[r]] = solution.row(r).transpose();
  }
  for(Vec& q : x)
    q = q / scale + center;
  return x;
}

} // namespace developable_reference

#endif
