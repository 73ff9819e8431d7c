#include "widgets/view3d/cloth_surface.h"

#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <algorithm>
#include <array>
#include <vector>

namespace ballcloth::widgets {

namespace {

// Points at equal arc-length spacing along a polyline (n >= 2).
std::vector<Eigen::Vector3d> resample(const std::vector<Eigen::Vector3d>& c, int n) {
  std::vector<double> s(c.size(), 0.0);
  for (std::size_t i = 1; i < c.size(); ++i) s[i] = s[i - 1] + (c[i] - c[i - 1]).norm();
  std::vector<Eigen::Vector3d> out;
  out.reserve(n);
  std::size_t seg = 1;
  for (int k = 0; k < n; ++k) {
    const double target = s.back() * k / (n - 1);
    while (seg + 1 < c.size() && s[seg] < target) ++seg;
    const double len = s[seg] - s[seg - 1];
    const double f = len > 0 ? std::clamp((target - s[seg - 1]) / len, 0.0, 1.0) : 0.0;
    out.push_back(c[seg - 1] + f * (c[seg] - c[seg - 1]));
  }
  return out;
}

}  // namespace

vtkSmartPointer<vtkPolyData> buildClothSurface(const model::Equilibrium& eq, double radiusMm,
                                               int samplesAlong, int samplesAcross) {
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  if (!eq.ok() || samplesAlong < 2 || samplesAcross < 2) return poly;
  for (const auto& c : eq.curves) {
    if (c.size() < 2) return poly;
  }
  std::array<std::vector<Eigen::Vector3d>, 3> curves;
  for (int i = 0; i < 3; ++i) curves[i] = resample(eq.curves[i], samplesAlong);

  auto points = vtkSmartPointer<vtkPoints>::New();
  auto tris = vtkSmartPointer<vtkCellArray>::New();
  const double rMin = radiusMm * kClothClearance;
  for (int i = 0; i < 3; ++i) {
    const auto& ci = curves[i];
    const auto& cj = curves[(i + 1) % 3];
    const vtkIdType base = points->GetNumberOfPoints();
    for (int a = 0; a < samplesAlong; ++a) {
      for (int b = 0; b < samplesAcross; ++b) {
        const double t = static_cast<double>(b) / (samplesAcross - 1);
        Eigen::Vector3d p = (1 - t) * ci[a] + t * cj[a];
        const Eigen::Vector3d d = p - eq.xG;
        if (d.norm() < rMin && d.norm() > 1e-9) p = eq.xG + d.normalized() * rMin;
        points->InsertNextPoint(p.x(), p.y(), p.z());
      }
    }
    auto id = [&](int a, int b) { return base + a * samplesAcross + b; };
    for (int a = 0; a + 1 < samplesAlong; ++a) {
      for (int b = 0; b + 1 < samplesAcross; ++b) {
        if (a > 0) {  // row 0 is the single lowest point: one triangle per quad there
          const vtkIdType t0[3] = {id(a, b), id(a + 1, b), id(a, b + 1)};
          tris->InsertNextCell(3, t0);
        }
        const vtkIdType t1[3] = {id(a, b + 1), id(a + 1, b), id(a + 1, b + 1)};
        tris->InsertNextCell(3, t1);
      }
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(tris);
  return poly;
}

}  // namespace ballcloth::widgets
