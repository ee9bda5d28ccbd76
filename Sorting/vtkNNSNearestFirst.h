// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSNearestFirst.h
 * @brief  Indices of depth keys, nearest first, by a counting sort (private).
 *
 * The depth order the graph sort falls back on where its relation says nothing
 * (OrderByRelationThenDepth, vtkNNSRelationThenDepth.h), and the roots of the exterior
 * graph's walk (vtkNNSExteriorGraphOrder.h).
 */

#ifndef vtkNNSNearestFirst_h
#define vtkNNSNearestFirst_h

#include <cstdint>
#include <vector>

namespace nnsvolume
{

/**
 * The indices of `key`, nearest (smallest) first: a counting sort into buckets over the
 * finite keys' range -- about eight buckets a key, a multiple of 64, at least 64 and at most
 * 16,384 -- which sorts without compares (each an unpredictable branch in a comparison
 * sort).  Keys in one bucket, closer than a 16,384th of the range in a large set (much less
 * than a cell's size), keep their index order; keys that are not numbers, and -infinity, come
 * in the nearest bucket, +infinity in the farthest where the finite keys differ.
 */
std::vector<std::int32_t> NearestFirst(const std::vector<double>& key);

}

#endif
