#include "device/simulation/cloth_lattice.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ballcloth::device {
namespace {

struct Offset {
  int di;
  int dj;
};

// |i a + j b|^2 / h^2 for the lattice vector i a + j b.
int squaredLength(int i, int j) { return i * i + j * j - i * j; }

int gcd(int p, int q) { return q == 0 ? std::abs(p) : gcd(q, p % q); }

// The primitive lattice vectors (gcd(i, j) = 1: no node between their ends) of squared length
// squared, one of each ± pair. A non-primitive vector is a chain of shorter collinear members
// and adds no constraint.
std::vector<Offset> shellOffsets(int squared) {
  std::vector<Offset> out;
  for (int i = -8; i <= 8; ++i) {
    for (int j = -8; j <= 8; ++j) {
      if (squaredLength(i, j) != squared || gcd(i, j) != 1) continue;
      // One of each ± pair: the first non-zero of (i, j) positive.
      if (i < 0 || (i == 0 && j < 0)) continue;
      out.push_back({i, j});
    }
  }
  return out;
}

// The squared lengths of the first primitive shells: h, √3 h, √7 h, √13 h, √19 h, √21 h.
constexpr int kShellSquaredLengths[] = {1, 3, 7, 13, 19, 21};
constexpr Offset kShell1[] = {{1, 0}, {0, 1}, {1, 1}};
constexpr Offset kShell2[] = {{1, 2}, {2, 1}, {1, -1}};

double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& v) {
  return u.x() * v.y() - u.y() * v.x();
}

}  // namespace

std::optional<Eigen::Vector3d> barycentric(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                           const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double area = cross(b - a, c - a);
  if (!(std::abs(area) > 1e-12 * std::max(1.0, (b - a).squaredNorm() + (c - a).squaredNorm()))) {
    return std::nullopt;
  }
  const double wb = cross(p - a, c - a) / area;
  const double wc = cross(b - a, p - a) / area;
  return Eigen::Vector3d(1.0 - wb - wc, wb, wc);
}

ClothLattice::ClothLattice(double A, int divisions, int shells)
    : A_(A), n_(divisions), shells_(shells) {
  if (!std::isfinite(A) || A <= 0.0) {
    throw std::invalid_argument("cloth lattice: the side A must be > 0 mm");
  }
  if (divisions < 2 || divisions > 64) {
    throw std::invalid_argument("cloth lattice: divisions must be in [2, 64], got " +
                                std::to_string(divisions));
  }
  if (shells < 1 || shells > kMaxShells) {
    throw std::invalid_argument("cloth lattice: member shells must be in [1, " +
                                std::to_string(kMaxShells) + "], got " + std::to_string(shells));
  }
  const int n = n_;
  h_ = A / (std::sqrt(3.0) * n);
  const Eigen::Vector2d a(0.0, h_);
  const Eigen::Vector2d b(std::sqrt(3.0) / 2.0 * h_, -0.5 * h_);
  const auto inside = [n](int i, int j) { return 2 * i - j >= -n && i + j <= n && i - 2 * j <= n; };
  const int width = 2 * n + 1;
  std::vector<int> index(static_cast<std::size_t>(width * width), -1);
  const auto at = [&](int i, int j) -> int {
    if (i < -n || i > n || j < -n || j > n || !inside(i, j)) return -1;
    return index[static_cast<std::size_t>((i + n) * width + (j + n))];
  };
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      if (!inside(i, j)) continue;
      index[static_cast<std::size_t>((i + n) * width + (j + n))] = static_cast<int>(nodes_.size());
      nodes_.push_back(i * a + j * b);
    }
  }
  corners_ = {at(-n, -n), at(0, n), at(n, 0)};  // X1 = -n (a + b), X2 = n b, X3 = n a

  const auto addShell = [&](const auto& offsets, int shell) {
    for (int i = -n; i <= n; ++i) {
      for (int j = -n; j <= n; ++j) {
        const int from = at(i, j);
        if (from < 0) continue;
        for (const Offset& o : offsets) {
          const int to = at(i + o.di, j + o.dj);
          if (to < 0) continue;
          members_.push_back({from, to, (nodes_[to] - nodes_[from]).norm(), shell});
        }
      }
    }
  };
  for (int shell = 1; shell <= shells; ++shell) {
    addShell(shellOffsets(kShellSquaredLengths[shell - 1]), shell);
  }

  const auto addTriangle = [&](int p, int q, int r) {
    if (cross(nodes_[q] - nodes_[p], nodes_[r] - nodes_[p]) < 0.0) std::swap(q, r);
    triangles_.push_back({p, q, r});
  };
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const int p = at(i, j);
      if (p < 0) continue;
      // The two elementary triangles of the cell at (i, j): p, p + a, p + a + b and p, p + b,
      // p + a + b.
      const int pa = at(i + 1, j);
      const int pb = at(i, j + 1);
      const int pab = at(i + 1, j + 1);
      if (pa >= 0 && pab >= 0) addTriangle(p, pa, pab);
      if (pb >= 0 && pab >= 0) addTriangle(p, pb, pab);
      // Along a side, two boundary nodes √3 h apart share two first neighbours, of which only
      // one lies in the cloth: the obtuse triangle they span with it is cloth no elementary
      // triangle covers.
      for (const Offset& o : kShell2) {
        const int q = at(i + o.di, j + o.dj);
        if (q < 0) continue;
        // The common first neighbours of p and q: offsets c with c and o - c both in shell 1.
        int common[2] = {-1, -1};
        int found = 0;
        for (const Offset& s : kShell1) {
          for (int sign : {1, -1}) {
            const int ci = sign * s.di;
            const int cj = sign * s.dj;
            const int ri = o.di - ci;
            const int rj = o.dj - cj;
            if (ri * ri + rj * rj - ri * rj != 1) continue;
            if (found < 2) common[found] = at(i + ci, j + cj);
            ++found;
          }
        }
        if (found != 2) continue;
        if ((common[0] >= 0) == (common[1] >= 0)) continue;
        addTriangle(p, q, common[0] >= 0 ? common[0] : common[1]);
      }
    }
  }
}

bool ClothLattice::isCorner(int node) const {
  return std::find(corners_.begin(), corners_.end(), node) != corners_.end();
}

std::optional<LatticeLocation> ClothLattice::locateFlat(const Eigen::Vector2d& Xmm) const {
  constexpr double kEdgeTolerance = 1e-9;
  for (std::size_t t = 0; t < triangles_.size(); ++t) {
    const auto& tri = triangles_[t];
    const auto w = barycentric(Xmm, nodes_[tri[0]], nodes_[tri[1]], nodes_[tri[2]]);
    if (w && w->minCoeff() >= -kEdgeTolerance) {
      return LatticeLocation{static_cast<int>(t), *w};
    }
  }
  return std::nullopt;
}

}  // namespace ballcloth::device
