// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSConvexPolygon.h
 * @brief  A convex polygon in 3-D and what the boundary tree does with one: classify it
 *         against a plane, clip it by one, measure it, overlap two coplanar ones (private).
 *
 * The exterior space (vtkNNSExteriorSpace.h) is built of these: the boundary faces and their
 * pieces in the BSP tree of the boundary faces (vtkNNSBoundaryTree.h), and the pieces of
 * splitting plane between two of its leaves.
 */

#ifndef vtkNNSConvexPolygon_h
#define vtkNNSConvexPolygon_h

#include <array>
#include <cstddef>
#include <initializer_list>
#include <vector>

namespace nnsvolume
{

/**
 * A convex polygon's points: up to 4 (the faces of the common cells, and most of their
 * pieces) in place, more on the heap -- building the tree splits and clips polygons by the
 * hundred thousand, and an allocation each would be most of its time.
 */
class ConvexPolygon
{
public:
  using Point = std::array<double, 3>;
  /// A plane n.x + d = 0 with a unit normal; its front is the positive side.
  struct Plane
  {
    double N[3];
    double D;
  };
  /// Where a polygon lies with respect to a plane; Back and Front also index the two sides.
  enum Side
  {
    Back = 0,
    Front = 1,
    On = 2,
    Both = 3
  };

  ConvexPolygon() = default;
  explicit ConvexPolygon(size_t n) { this->resize(n); }
  ConvexPolygon(std::initializer_list<Point> points)
  {
    for (const Point& p : points)
    {
      this->push_back(p);
    }
  }
  size_t size() const { return this->Size; }
  bool empty() const { return this->Size == 0; }
  Point* data() { return this->Heap.empty() ? this->Inline.data() : this->Heap.data(); }
  const Point* data() const { return this->Heap.empty() ? this->Inline.data() : this->Heap.data(); }
  Point& operator[](size_t i) { return this->data()[i]; }
  const Point& operator[](size_t i) const { return this->data()[i]; }
  const Point* begin() const { return this->data(); }
  const Point* end() const { return this->data() + this->Size; }
  Point* begin() { return this->data(); }
  Point* end() { return this->data() + this->Size; }
  void clear()
  {
    this->Size = 0;
    this->Heap.clear();
  }
  void resize(size_t n)
  {
    if (n > this->Inline.size() && this->Heap.empty())
    {
      this->Heap.assign(this->Inline.begin(), this->Inline.begin() + this->Size);
    }
    if (!this->Heap.empty() || n > this->Inline.size())
    {
      this->Heap.resize(n);
    }
    this->Size = n;
  }
  void push_back(const Point& p)
  {
    this->resize(this->Size + 1);
    (*this)[this->Size - 1] = p;
  }

  /// The plane's value at p: positive in front, negative behind.
  static double Evaluate(const Plane& plane, const Point& p)
  {
    return plane.N[0] * p[0] + plane.N[1] * p[1] + plane.N[2] * p[2] + plane.D;
  }
  /// Where the polygon lies with respect to the plane, within eps.
  Side Classify(const Plane& plane, double eps) const;
  /// The part of the polygon on `side` (Back or Front) of the plane (vertices within eps kept
  /// on both); empty where fewer than 3 points remain.
  ConvexPolygon Clip(const Plane& plane, double eps, int side) const;
  /// Twice the area of the (planar) polygon.
  double TwiceArea() const;
  /// Do convex polygons a and b, in one plane of normal n, overlap by more than eps?
  static bool Overlap(
    const ConvexPolygon& a, const ConvexPolygon& b, const double n[3], double eps);

private:
  std::array<Point, 4> Inline;
  std::vector<Point> Heap; // all the points, once there are more than 4
  size_t Size = 0;
};

}

#endif
