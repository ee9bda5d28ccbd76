// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSSpatialOrder.h
 * @brief  The cells' order along a space-filling curve through their centres (private).
 *
 * Not a stage of the paper's sort, but of its memory: ConvexCells renumbers the cells in
 * this order when it builds them, so that cells near each other in space are near each
 * other in memory.  The exact sort's walks go from cell to neighbouring cell, and meshes
 * often come numbered in no spatial order (gmsh's are close to random).
 */

#ifndef vtkNNSSpatialOrder_h
#define vtkNNSSpatialOrder_h

#include <cstdint>
#include <vector>

class vtkDataSet;

namespace nnsvolume
{

class ConvexCells;

/**
 * The cells in the order of their centres (the means of their points, read from input)
 * along a Z-order (Morton) curve through the centres' box: entry i is the cell that comes
 * i-th.  Ties keep the cells' order.
 */
std::vector<std::int32_t> SpatialOrder(const ConvexCells& cells, vtkDataSet* input);

}

#endif
