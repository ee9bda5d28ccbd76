// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSExteriorSpace.h
 * @brief  The empty space of a mesh as convex regions, for the exact sort (private).
 *
 * Along a viewing ray the cells of a non-convex mesh come in runs: within a run each
 * cell shares the face the ray crosses with the next, and that face's plane orders the two
 * with no test; between runs the ray crosses empty space -- outside the mesh, a hole, a
 * cavity.  The empty space inside the mesh's bounding box is cut here into convex regions,
 * the exterior leaves of a BSP tree of the mesh's boundary faces (as in BSP-XMPVO: Comba,
 * Klosowski, Max, Mitchell, Silva and Williams 1999, "Fast polyhedral cell sorting for
 * interactive rendering of unstructured grids", who use such a tree of the boundary faces
 * to order what MPVO cannot).  The cells and the leaves together fill the box and are all
 * convex, so along any ray each region met shares a piece of plane with the next one; the
 * side of that plane the eye is on orders the two.  Those pieces of plane -- between a cell
 * and a leaf (part of a boundary face), two leaves (part of a splitting plane), or two
 * cells (coplanar boundary faces of a sliding interface) -- are found once, when the mesh
 * changes; for a view, each is one plane evaluation, and the order of the whole mesh is a
 * topological order of cells and leaves (the leaves are not drawn).  No pair of boundary
 * cells is compared per view: comparing them is what makes a non-convex mesh cost more than
 * the centre sort.
 *
 * What it cannot see: cells that overlap each other (a leaf found both outside one cell's
 * face and inside another's) and the faces ConvexCells could not orient (a decomposed
 * polyhedron folded over its neighbour).  Their cells are listed (GetTestedCells()); the
 * sort compares them with the screen tests and a plane each pair keeps, found once
 * (GetSeparatingPlanes()) in place of the paper's tests 3 to 5 -- with the plane alone
 * where the two overlap for certain (GetPairsOverlap()).  A cell that overlaps another for
 * certain has no relations through leaves in the order (GetNumberOfOrderingAdjacencies()):
 * the leaves around it may lie partly inside the other cell.  The tree is not built (IsBuilt()
 * false, and the sort compares all boundary pairs instead) when the mesh has no boundary
 * face with a plane, when the tree would grow beyond a bounded size, or when faces are too
 * small for its tolerance.
 *
 * Build's steps use the boundary faces (vtkNNSBoundaryFaces.h), their BSP tree
 * (vtkNNSBoundaryTree.h) and its leaves (vtkNNSTreeLeaves.h).  Not part of the public API,
 * nor exported: the unit tests link the object library it is built into
 * (Sorting/CMakeLists.txt).
 */

#ifndef vtkNNSExteriorSpace_h
#define vtkNNSExteriorSpace_h

#include "vtkNNSBoundaryTree.h"
#include "vtkNNSConvexCells.h"
#include "vtkNNSConvexPolygon.h"

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace nnsvolume
{
class TreeLeaves;

class ExteriorSpace
{
public:
  /// A piece of plane between two regions: cells are 0 .. n-1, exterior leaves n and on.
  /// Back lies on the negative side of plane Plane (n.x + d < 0), Front on the positive.
  struct Adjacency
  {
    std::int32_t Back;
    std::int32_t Front;
    std::int32_t Plane;
  };
  using Plane = ConvexPolygon::Plane;

  /// Build from the boundary faces of `cells` (their planes must be computed) and the
  /// model points.  With `keepRegions`, keep what FindRegion needs too (the tests' brute-force
  /// check; the sort has no use for it).  Returns IsBuilt().
  bool Build(const ConvexCells& cells, const double* model, bool keepRegions = false);
  void Clear();

  bool IsBuilt() const { return this->Built; }
  /// Why it was not built (empty when it was).
  const std::string& GetReason() const { return this->Reason; }
  /// The bounding box (xmin, xmax, ymin, ...) the leaves fill: a perspective eye inside it
  /// may lie in a leaf, whose relations then include ones along rays behind the eye.
  const double* GetBounds() const { return this->Bounds; }
  std::int32_t GetNumberOfLeaves() const { return this->NumberOfLeaves; }
  /// Every piece of plane between two regions.
  const std::vector<Adjacency>& GetAdjacencies() const { return this->Adjacencies; }
  /// The order's pieces: the first this many of GetAdjacencies() -- with LeavesLeftOut(),
  /// all but those between a leaf and a cell of GetOverlappingCells() (PutLeftOutLast says
  /// why).
  size_t GetNumberOfOrderingAdjacencies() const { return this->OrderingAdjacencies; }
  /// The planes of the tree's nodes, which Adjacency::Plane indexes.
  const std::vector<Plane>& GetPlanes() const { return this->Planes; }
  /// After Build with keepRegions: the empty region holding point x inside GetBounds() --
  /// its id (n and on, as in GetAdjacencies()) -- or -1 where x lies in a solid leaf (inside
  /// the mesh, as far as the boundary faces say).  -1 without keepRegions.
  std::int32_t FindRegion(const ConvexPolygon::Point& x) const;
  /// Pairs of cells whose relation the tree does not give -- cells that overlap (both touch a
  /// leaf found inside one and outside the other), cells with a face in common that could
  /// not be oriented -- each once, (smaller, larger): the sort compares them with the
  /// paper's tests.
  const std::vector<std::pair<std::int32_t, std::int32_t>>& GetTestedPairs() const
  {
    return this->TestedPairs;
  }
  /// The cells of the tested pairs, ascending.
  const std::vector<std::int32_t>& GetTestedCells() const { return this->TestedCells; }
  /// Per tested pair, a plane with its first cell on the negative side and its second on
  /// the positive (FindSeparatingPlane); where the two overlap, the plane of their least
  /// overlap; a NaN normal where neither exists (no planes, points not numbers).  The
  /// pair's order in any view is the eye's side of it (CompareSeparated).
  const std::vector<std::array<double, 4>>& GetSeparatingPlanes() const
  {
    return this->SeparatingPlanes;
  }
  /// Per tested pair, 1 where its two cells overlap for certain (FindSeparatingPlane's
  /// `overlapping`; its plane is the plane of least overlap): their overlap has volume, so
  /// their projections overlap in every view and the pair needs no screen test
  /// (CompareOverlapping).  0 for the other pairs.
  const std::vector<std::uint8_t>& GetPairsOverlap() const { return this->PairsOverlap; }
  /// The cells with planes of the tested pairs that may not overlap, ascending: those whose
  /// screen data the pairs' comparison needs in each view.
  const std::vector<std::int32_t>& GetScreenTestedCells() const { return this->ScreenTestedCells; }
  /// The cells of the tested pairs that overlap for certain, ascending: no order of them is
  /// right along every ray.
  const std::vector<std::int32_t>& GetOverlappingCells() const { return this->OverlappingCells; }
  /// Whether the overlapping cells' pieces of plane with leaves are left out of the order:
  /// where at least one cell in 200 overlaps another for certain (PutLeftOutLast says why).
  bool LeavesLeftOut() const
  {
    return !this->OverlappingCells.empty() &&
      200 * this->OverlappingCells.size() >= this->CellCount;
  }
  /// With LeavesLeftOut(), each cell's centre (the mean of its points), in floats, less
  /// GetCentreOrigin(): the order's depth key (see GraphOrder).  Empty else.
  const std::vector<std::array<float, 3>>& GetCellCentres() const { return this->CellCentres; }
  const double* GetCentreOrigin() const { return this->CentreOrigin; }

  /// Counts for the profile: fragments, tree nodes, leaves, leaves found both inside and
  /// outside, pairs of boundary faces facing each other across an edge.
  long long Fragments = 0, Nodes = 0, AllLeaves = 0, Conflicts = 0, FacingPairs = 0;

  size_t GetMemorySize() const;

private:
  bool MeasureBox(const BoundaryFaces& faces, const double* model, double& diagonal, double& scale);
  bool BuildTree(
    const BoundaryFaces& faces, const double* model, BoundaryTree& tree, double& diagonal);
  void FindTestedPairs(
    const ConvexCells& cells, const BoundaryFaces& faces, const TreeLeaves& leaves);
  void AddPairsAroundConflicts(const TreeLeaves& leaves);
  void AddFacingPairs(const ConvexCells& cells, const BoundaryFaces& faces);
  void FinishTestedPairs(const ConvexCells& cells);
  void FindPairPlanes(const ConvexCells& cells, const double* model);
  void ListCellsOfPairs(const ConvexCells& cells, const double* model);
  std::vector<std::int32_t> CellsOfPairs(std::uint8_t overlapping) const;
  void ComputeCellCentres(const ConvexCells& cells, const double* model);
  void FindAdjacencies(const BoundaryTree& tree, const TreeLeaves& leaves);
  void AddSlidingInterfaces(const BoundaryTree& tree, std::int32_t k);
  void PutLeftOutLast();

  bool Built = false;
  std::string Reason;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  std::int32_t NumberOfLeaves = 0;
  std::vector<Adjacency> Adjacencies;
  std::vector<Plane> Planes;
  std::vector<std::pair<std::int32_t, std::int32_t>> TestedPairs;
  std::vector<std::int32_t> TestedCells;
  std::vector<std::array<double, 4>> SeparatingPlanes;
  std::vector<std::uint8_t> PairsOverlap;
  std::vector<std::int32_t> ScreenTestedCells;
  std::vector<std::int32_t> OverlappingCells;
  std::vector<std::array<float, 3>> CellCentres;
  double CentreOrigin[3] = { 0, 0, 0 };
  size_t OrderingAdjacencies = 0;
  size_t CellCount = 0;
  // With keepRegions: the tree's nodes and planes, and each leaf's region (FindRegion).
  BoundaryTree RegionTree;
  std::vector<std::int32_t> LeafRegions;
};

}

#endif
