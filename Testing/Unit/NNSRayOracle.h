// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file NNSRayOracle.h
 * @brief An independent check of a back-to-front cell order by ray casting.
 *
 * The oracle knows nothing of the sort it checks (it uses VTK only).  It casts a jittered grid
 * of rays from a camera, clips every ray against each linear 3-D cell taken as the convex
 * intersection of its face planes, and reads off which cell lies in front of which along the
 * ray.  A visibility order (the paper's section 3) must draw the rear one of every such pair
 * first; every pair that it does not is a violation.
 *
 * Each face's plane goes through the face centroid with Newell's normal (the paper's section
 * 4), oriented away from the cell centroid, so two cells that share a face share its plane and
 * their intervals along a ray meet exactly.  A cell with a non-planar face is taken instead as
 * the solid bounded by its faces fanned into triangles from their centroids (the interval is
 * the span of the ray's crossings): a shared face gives both cells the same triangles, and the
 * cells round an edge all end on that edge, where the planes would leave overlapping slivers.
 */
#ifndef NNSRayOracle_h
#define NNSRayOracle_h

#include "vtkCamera.h"
#include "vtkCell3D.h"
#include "vtkCellType.h"
#include "vtkHexagonalPrism.h"
#include "vtkHexahedron.h"
#include "vtkIdList.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkPentagonalPrism.h"
#include "vtkPoints.h"
#include "vtkPyramid.h"
#include "vtkTetra.h"
#include "vtkUnstructuredGrid.h"
#include "vtkWedge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace nnsoracle
{
/**
 * What CountViolations found.  Violations counts each unordered pair of cells once, however
 * many rays show it, plus each ray-hit cell that the order leaves out.  Examples holds up to 10
 * violations as (front cell, rear cell) pairs where the front cell came first, or as
 * (missing cell, -1).
 */
struct OracleResult
{
  long long Violations = 0;
  long long PairsChecked = 0;
  // Pairs seen in both orders, each on some rays: a genuine cycle of two cells (non-planar
  // faces seen edge-on can do this), which no order satisfies.  They are not violations.
  long long Contradictions = 0;
  long long RaysCast = 0;
  std::vector<std::pair<vtkIdType, vtkIdType>> Examples;
};

namespace detail
{
struct Plane
{
  double Normal[3];
  double Offset; // inside is Normal . x + Offset <= 0
};

struct ConvexCell
{
  vtkIdType Id = -1;
  double Center[3] = { 0.0, 0.0, 0.0 };
  double Radius = 0.0;
  std::vector<Plane> Planes;
  // Set only for a cell with a non-planar face: its faces as triangles (9 coordinates each),
  // fanned from the face centroids.
  std::vector<std::array<double, 9>> Triangles;
};

struct Hit
{
  double Entry;
  double Exit;
  vtkIdType Id;
};

template <typename CellT>
std::vector<std::vector<vtkIdType>> CellFaces()
{
  vtkNew<CellT> cell;
  std::vector<std::vector<vtkIdType>> faces;
  for (int f = 0; f < cell->GetNumberOfFaces(); ++f)
  {
    const vtkIdType* pts = nullptr;
    const vtkIdType n = cell->GetFacePoints(f, pts);
    faces.emplace_back(pts, pts + n);
  }
  return faces;
}

/**
 * Cyclic faces, as local point indices, of each fixed-topology linear 3-D cell.  VTK's
 * voxel faces come in pixel order, which is not a polygon, so they are reordered.
 */
inline const std::vector<std::vector<vtkIdType>>& FaceTable(int cellType)
{
  static const std::vector<std::vector<vtkIdType>> empty;
  static const std::vector<std::vector<vtkIdType>> voxel = { { 0, 2, 6, 4 }, { 1, 5, 7, 3 },
    { 0, 4, 5, 1 }, { 2, 3, 7, 6 }, { 0, 1, 3, 2 }, { 4, 6, 7, 5 } };
  static const std::vector<std::vector<vtkIdType>> tetra = CellFaces<vtkTetra>();
  static const std::vector<std::vector<vtkIdType>> hexahedron = CellFaces<vtkHexahedron>();
  static const std::vector<std::vector<vtkIdType>> wedge = CellFaces<vtkWedge>();
  static const std::vector<std::vector<vtkIdType>> pyramid = CellFaces<vtkPyramid>();
  static const std::vector<std::vector<vtkIdType>> pentagonal = CellFaces<vtkPentagonalPrism>();
  static const std::vector<std::vector<vtkIdType>> hexagonal = CellFaces<vtkHexagonalPrism>();
  switch (cellType)
  {
    case VTK_TETRA:
      return tetra;
    case VTK_VOXEL:
      return voxel;
    case VTK_HEXAHEDRON:
      return hexahedron;
    case VTK_WEDGE:
      return wedge;
    case VTK_PYRAMID:
      return pyramid;
    case VTK_PENTAGONAL_PRISM:
      return pentagonal;
    case VTK_HEXAGONAL_PRISM:
      return hexagonal;
    default:
      return empty;
  }
}

inline int ExpectedPointCount(int cellType)
{
  switch (cellType)
  {
    case VTK_TETRA:
      return 4;
    case VTK_VOXEL:
    case VTK_HEXAHEDRON:
      return 8;
    case VTK_WEDGE:
      return 6;
    case VTK_PYRAMID:
      return 5;
    case VTK_PENTAGONAL_PRISM:
      return 10;
    case VTK_HEXAGONAL_PRISM:
      return 12;
    default:
      return -1;
  }
}

/**
 * Builds the half-space description of one cell from its faces, given as lists of global point
 * ids into `points` (already in world coordinates).  Returns false for a cell that is not a
 * usable convex solid: too few valid faces, or its centroid on (or outside) a face plane.
 */
inline bool BuildConvexCell(vtkIdType cellId, const std::vector<std::vector<vtkIdType>>& faces,
  const std::vector<vtkIdType>& cellPoints, const std::vector<double>& points, double scale,
  ConvexCell& cell)
{
  if (cellPoints.empty())
  {
    return false;
  }
  cell.Id = cellId;
  cell.Planes.clear();
  cell.Triangles.clear();
  bool planar = true;
  double c[3] = { 0.0, 0.0, 0.0 };
  for (vtkIdType id : cellPoints)
  {
    for (int k = 0; k < 3; ++k)
    {
      c[k] += points[3 * id + k];
    }
  }
  for (int k = 0; k < 3; ++k)
  {
    c[k] /= static_cast<double>(cellPoints.size());
    cell.Center[k] = c[k];
  }
  double r2 = 0.0;
  for (vtkIdType id : cellPoints)
  {
    r2 = std::max(r2, vtkMath::Distance2BetweenPoints(c, &points[3 * id]));
  }
  cell.Radius = std::sqrt(r2) * (1.0 + 1e-9) + 1e-12 * scale;

  for (const auto& face : faces)
  {
    if (face.size() < 3)
    {
      continue;
    }
    // Newell's method: the area-weighted normal of a possibly non-planar polygon.
    double n[3] = { 0.0, 0.0, 0.0 };
    double fc[3] = { 0.0, 0.0, 0.0 };
    for (std::size_t i = 0; i < face.size(); ++i)
    {
      const double* a = &points[3 * face[i]];
      const double* b = &points[3 * face[(i + 1) % face.size()]];
      n[0] += (a[1] - b[1]) * (a[2] + b[2]);
      n[1] += (a[2] - b[2]) * (a[0] + b[0]);
      n[2] += (a[0] - b[0]) * (a[1] + b[1]);
      for (int k = 0; k < 3; ++k)
      {
        fc[k] += a[k];
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      fc[k] /= static_cast<double>(face.size());
    }
    const double length = vtkMath::Norm(n);
    if (!(length > 1e-14 * scale * scale)) // also rejects NaN
    {
      continue; // a collapsed face (e.g. a degenerate hexahedron) bounds nothing
    }
    Plane plane;
    for (int k = 0; k < 3; ++k)
    {
      plane.Normal[k] = n[k] / length;
    }
    plane.Offset = -vtkMath::Dot(plane.Normal, fc);
    double side = vtkMath::Dot(plane.Normal, c) + plane.Offset;
    if (side > 0.0)
    {
      for (int k = 0; k < 3; ++k)
      {
        plane.Normal[k] = -plane.Normal[k];
      }
      plane.Offset = -plane.Offset;
      side = -side;
    }
    if (!(side < -1e-9 * scale))
    {
      return false; // flat cell: its centroid lies on a face plane
    }
    cell.Planes.push_back(plane);
    for (vtkIdType id : face)
    {
      const double off = vtkMath::Dot(plane.Normal, &points[3 * id]) + plane.Offset;
      planar = planar && std::fabs(off) <= 1e-9 * scale;
    }
  }
  if (cell.Planes.size() < 4)
  {
    return false;
  }
  if (!planar)
  {
    for (const auto& face : faces)
    {
      if (face.size() < 3)
      {
        continue;
      }
      double fc[3] = { 0.0, 0.0, 0.0 };
      for (vtkIdType id : face)
      {
        for (int k = 0; k < 3; ++k)
        {
          fc[k] += points[3 * id + k] / static_cast<double>(face.size());
        }
      }
      for (std::size_t i = 0; i < face.size(); ++i)
      {
        const double* a = &points[3 * face[i]];
        const double* b = &points[3 * face[(i + 1) % face.size()]];
        cell.Triangles.push_back({ a[0], a[1], a[2], b[0], b[1], b[2], fc[0], fc[1], fc[2] });
      }
    }
  }
  return true;
}

/**
 * The ray parameters where the ray crosses the triangle, Moller and Trumbore's test.
 */
inline bool CrossTriangle(
  const std::array<double, 9>& tri, const double origin[3], const double direction[3], double& t)
{
  const double e1[3] = { tri[3] - tri[0], tri[4] - tri[1], tri[5] - tri[2] };
  const double e2[3] = { tri[6] - tri[0], tri[7] - tri[1], tri[8] - tri[2] };
  double p[3];
  vtkMath::Cross(direction, e2, p);
  const double det = vtkMath::Dot(e1, p);
  if (det == 0.0)
  {
    return false;
  }
  const double s[3] = { origin[0] - tri[0], origin[1] - tri[1], origin[2] - tri[2] };
  const double u = vtkMath::Dot(s, p) / det;
  if (u < 0.0 || u > 1.0)
  {
    return false;
  }
  double q[3];
  vtkMath::Cross(s, e1, q);
  const double v = vtkMath::Dot(direction, q) / det;
  if (v < 0.0 || u + v > 1.0)
  {
    return false;
  }
  t = vtkMath::Dot(e2, q) / det;
  return std::isfinite(t);
}

/**
 * The interval [entry, exit] of the ray origin + t * direction (unit direction) inside the
 * cell, with t >= tMin.  Returns false if the ray misses.
 */
inline bool ClipRay(const ConvexCell& cell, const double origin[3], const double direction[3],
  double tMin, double& entry, double& exit)
{
  double w[3];
  vtkMath::Subtract(cell.Center, origin, w);
  const double along = vtkMath::Dot(w, direction);
  if (vtkMath::Dot(w, w) - along * along > cell.Radius * cell.Radius || along + cell.Radius < tMin)
  {
    return false;
  }
  if (!cell.Triangles.empty())
  {
    // A cell with non-planar faces: the span of the ray's crossings of its triangulated
    // surface.  Neighbours share these triangles, so the cells still fill space without gaps
    // or overlaps; planes through non-planar faces would leave slivers near the edges, where
    // cells that only share an edge would seem to lie one behind the other.
    int crossings = 0;
    entry = std::numeric_limits<double>::infinity();
    exit = -std::numeric_limits<double>::infinity();
    for (const auto& tri : cell.Triangles)
    {
      double t;
      if (CrossTriangle(tri, origin, direction, t) && t > tMin)
      {
        ++crossings;
        entry = std::min(entry, t);
        exit = std::max(exit, t);
      }
    }
    if (crossings % 2 == 1 && std::isfinite(tMin))
    {
      entry = tMin; // the ray starts inside the cell
    }
    else if (crossings < 2)
    {
      return false;
    }
    return std::isfinite(entry) && std::isfinite(exit) && entry < exit;
  }
  entry = tMin;
  exit = std::numeric_limits<double>::infinity();
  for (const Plane& plane : cell.Planes)
  {
    const double distance = vtkMath::Dot(plane.Normal, origin) + plane.Offset;
    const double rate = vtkMath::Dot(plane.Normal, direction);
    if (std::fabs(rate) < 1e-300)
    {
      if (distance > 0.0)
      {
        return false;
      }
      continue;
    }
    const double t = -distance / rate;
    if (rate > 0.0)
    {
      exit = std::min(exit, t);
    }
    else
    {
      entry = std::max(entry, t);
    }
    if (!(entry < exit))
    {
      return false;
    }
  }
  return std::isfinite(entry) && std::isfinite(exit);
}
} // namespace detail

/**
 * Counts the pairs of cells that `backToFront` puts in the wrong order for `camera`, by casting
 * raysX x raysY rays, one jittered inside each pixel of a grid covering the projection of the
 * grid's (model-transformed) bounds.  Perspective rays start at the eye; parallel rays run along
 * the whole line in the direction of projection.  When the eye is inside or too close to the
 * bounds, the perspective window is the camera's view angle (aspect 1) instead.  Cells that are
 * not linear 3-D cells are ignored; degenerate cells are skipped.  If a cell id occurs several
 * times in the order, its first position counts.
 */
inline OracleResult CountViolations(vtkUnstructuredGrid* grid, vtkCamera* camera,
  vtkMatrix4x4* model, const std::vector<vtkIdType>& backToFront, int raysX, int raysY,
  unsigned seed = 1)
{
  OracleResult result;
  if (!grid || !camera || !grid->GetPoints() || raysX <= 0 || raysY <= 0)
  {
    return result;
  }
  const vtkIdType numPoints = grid->GetNumberOfPoints();
  const vtkIdType numCells = grid->GetNumberOfCells();
  if (numPoints <= 0 || numCells <= 0)
  {
    return result;
  }

  // World coordinates of all points.
  std::vector<double> points(3 * static_cast<std::size_t>(numPoints));
  double bounds[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX,
    VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  for (vtkIdType i = 0; i < numPoints; ++i)
  {
    double p[4] = { 0.0, 0.0, 0.0, 1.0 };
    grid->GetPoints()->GetPoint(i, p);
    if (model)
    {
      model->MultiplyPoint(p, p);
      if (p[3] != 0.0 && p[3] != 1.0)
      {
        for (int k = 0; k < 3; ++k)
        {
          p[k] /= p[3];
        }
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      points[3 * i + k] = p[k];
      bounds[2 * k] = std::min(bounds[2 * k], p[k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], p[k]);
    }
  }
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  if (!(diagonal > 0.0) || !std::isfinite(diagonal))
  {
    return result;
  }
  // Touching cells meet within rounding; intervals shorter than this are grazes.
  const double overlapTolerance = 1e-7 * diagonal;
  const double minimumLength = 1e-6 * diagonal;

  // The convex cells.
  std::vector<detail::ConvexCell> cells;
  cells.reserve(static_cast<std::size_t>(numCells));
  {
    vtkNew<vtkIdList> ids;
    std::vector<vtkIdType> cellPoints;
    std::vector<std::vector<vtkIdType>> faces;
    vtkNew<vtkIdList> streamIds;
    for (vtkIdType cellId = 0; cellId < numCells; ++cellId)
    {
      const int type = grid->GetCellType(cellId);
      faces.clear();
      cellPoints.clear();
      bool valid = true;
      if (type == VTK_POLYHEDRON)
      {
        // GetFaceStream(id, vtkIdList*) is the one face stream call of VTK 9.1 to 9.7.
        grid->GetFaceStream(cellId, streamIds);
        const vtkIdType* stream = streamIds->GetPointer(0);
        const vtkIdType numFaces = streamIds->GetNumberOfIds() > 0 ? *stream++ : 0;
        if (numFaces < 4)
        {
          continue;
        }
        for (vtkIdType f = 0; f < numFaces && valid; ++f)
        {
          const vtkIdType n = *stream++;
          if (n < 0 || n > 100000)
          {
            valid = false;
            break;
          }
          faces.emplace_back(stream, stream + n);
          stream += n;
        }
        grid->GetCellPoints(cellId, ids);
      }
      else
      {
        const auto& table = detail::FaceTable(type);
        if (table.empty())
        {
          continue;
        }
        grid->GetCellPoints(cellId, ids);
        if (ids->GetNumberOfIds() != detail::ExpectedPointCount(type))
        {
          continue;
        }
        for (const auto& local : table)
        {
          std::vector<vtkIdType> face;
          for (vtkIdType l : local)
          {
            face.push_back(ids->GetId(l));
          }
          faces.push_back(std::move(face));
        }
      }
      for (vtkIdType i = 0; i < ids->GetNumberOfIds(); ++i)
      {
        cellPoints.push_back(ids->GetId(i));
      }
      for (const auto& face : faces)
      {
        for (vtkIdType id : face)
        {
          valid = valid && id >= 0 && id < numPoints;
        }
      }
      for (vtkIdType id : cellPoints)
      {
        valid = valid && id >= 0 && id < numPoints;
      }
      detail::ConvexCell cell;
      if (valid && detail::BuildConvexCell(cellId, faces, cellPoints, points, diagonal, cell))
      {
        cells.push_back(std::move(cell));
      }
    }
  }

  // Where each cell is drawn; -1 for a cell the order leaves out.
  std::vector<vtkIdType> position(static_cast<std::size_t>(numCells), -1);
  for (std::size_t i = 0; i < backToFront.size(); ++i)
  {
    const vtkIdType id = backToFront[i];
    if (id >= 0 && id < numCells && position[id] < 0)
    {
      position[id] = static_cast<vtkIdType>(i);
    }
  }

  // The camera frame.
  double eye[3], focal[3], up[3], direction[3], right[3], trueUp[3];
  camera->GetPosition(eye);
  camera->GetFocalPoint(focal);
  camera->GetViewUp(up);
  vtkMath::Subtract(focal, eye, direction);
  if (!(vtkMath::Normalize(direction) > 0.0))
  {
    return result;
  }
  vtkMath::Cross(direction, up, right);
  if (!(vtkMath::Normalize(right) > 1e-12))
  {
    double any[3];
    vtkMath::Perpendiculars(direction, right, any, 0.0);
  }
  vtkMath::Cross(right, direction, trueUp);
  vtkMath::Normalize(trueUp);
  const bool parallel = camera->GetParallelProjection() != 0;

  // The window, in view-plane coordinates: offsets for parallel rays, slopes for perspective.
  double window[4] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX };
  bool useViewAngle = false;
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)] };
    double v[3];
    vtkMath::Subtract(p, eye, v);
    double x = vtkMath::Dot(v, right);
    double y = vtkMath::Dot(v, trueUp);
    if (!parallel)
    {
      const double depth = vtkMath::Dot(v, direction);
      if (depth <= 1e-6 * diagonal)
      {
        useViewAngle = true;
        break;
      }
      x /= depth;
      y /= depth;
    }
    window[0] = std::min(window[0], x);
    window[1] = std::max(window[1], x);
    window[2] = std::min(window[2], y);
    window[3] = std::max(window[3], y);
  }
  if (useViewAngle)
  {
    const double half = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle()) / 2.0);
    window[0] = window[2] = -half;
    window[1] = window[3] = half;
  }
  if (!(window[1] >= window[0] && window[3] >= window[2]) || !std::isfinite(window[0]) ||
    !std::isfinite(window[1]) || !std::isfinite(window[2]) || !std::isfinite(window[3]))
  {
    return result;
  }
  // A small margin so that cells on the silhouette are crossed too.
  const double marginX = 1e-3 * (window[1] - window[0]);
  const double marginY = 1e-3 * (window[3] - window[2]);
  window[0] -= marginX;
  window[1] += marginX;
  window[2] -= marginY;
  window[3] += marginY;

  std::mt19937 random(seed);
  std::uniform_real_distribution<double> jitter(0.0, 1.0);
  std::unordered_map<std::uint64_t, unsigned char> pairs; // bits: 1, 2 orientations seen; 4 bad
  std::unordered_set<vtkIdType> missing;
  std::vector<std::pair<std::uint64_t, std::pair<vtkIdType, vtkIdType>>> wrong;
  std::vector<detail::Hit> hits;
  const double tMin = parallel ? -std::numeric_limits<double>::infinity() : 0.0;

  for (int iy = 0; iy < raysY; ++iy)
  {
    for (int ix = 0; ix < raysX; ++ix)
    {
      const double u = window[0] + (ix + jitter(random)) * (window[1] - window[0]) / raysX;
      const double v = window[2] + (iy + jitter(random)) * (window[3] - window[2]) / raysY;
      double origin[3], ray[3];
      for (int k = 0; k < 3; ++k)
      {
        if (parallel)
        {
          origin[k] = eye[k] + u * right[k] + v * trueUp[k];
          ray[k] = direction[k];
        }
        else
        {
          origin[k] = eye[k];
          ray[k] = direction[k] + u * right[k] + v * trueUp[k];
        }
      }
      vtkMath::Normalize(ray);
      ++result.RaysCast;

      hits.clear();
      for (const detail::ConvexCell& cell : cells)
      {
        double entry, exit;
        if (detail::ClipRay(cell, origin, ray, tMin, entry, exit) && exit - entry > minimumLength)
        {
          hits.push_back({ entry, exit, cell.Id });
        }
      }
      std::sort(hits.begin(), hits.end(),
        [](const detail::Hit& a, const detail::Hit& b)
        { return a.Entry < b.Entry || (a.Entry == b.Entry && a.Id < b.Id); });

      for (const detail::Hit& hit : hits)
      {
        if (position[hit.Id] < 0 && missing.insert(hit.Id).second)
        {
          ++result.Violations;
          if (result.Examples.size() < 10)
          {
            result.Examples.emplace_back(hit.Id, -1);
          }
        }
      }
      for (std::size_t i = 0; i < hits.size(); ++i)
      {
        for (std::size_t j = i + 1; j < hits.size(); ++j)
        {
          const detail::Hit& front = hits[i];
          const detail::Hit& rear = hits[j];
          if (front.Exit > rear.Entry + overlapTolerance)
          {
            continue; // overlapping intervals say nothing about the order
          }
          const vtkIdType low = std::min(front.Id, rear.Id);
          const vtkIdType high = std::max(front.Id, rear.Id);
          const std::uint64_t key =
            static_cast<std::uint64_t>(low) * static_cast<std::uint64_t>(numCells) +
            static_cast<std::uint64_t>(high);
          unsigned char& flags = pairs[key];
          const unsigned char seen = front.Id == low ? 1 : 2;
          if (flags & seen)
          {
            continue;
          }
          flags |= seen;
          const vtkIdType frontAt = position[front.Id];
          const vtkIdType rearAt = position[rear.Id];
          // Back to front: the front cell must be drawn after the rear one.
          if (frontAt >= 0 && rearAt >= 0 && frontAt < rearAt && !(flags & 4))
          {
            flags |= 4;
            wrong.emplace_back(key, std::make_pair(front.Id, rear.Id));
          }
        }
      }
    }
  }
  for (const auto& w : wrong)
  {
    if ((pairs[w.first] & 3) == 3)
    {
      ++result.Contradictions;
      continue;
    }
    ++result.Violations;
    if (result.Examples.size() < 10)
    {
      result.Examples.push_back(w.second);
    }
  }
  for (const auto& p : pairs)
  {
    if ((p.second & 3) == 3 && !(p.second & 4))
    {
      ++result.Contradictions;
    }
  }
  result.PairsChecked = static_cast<long long>(pairs.size());
  return result;
}
} // namespace nnsoracle

#endif
