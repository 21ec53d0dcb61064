// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ebrQueue.h
 * @brief The priority queues of the passes: entries ordered by key, ties by id, with a stamp that
 *        tells a stale entry at pop (lazy deletion).
 */
#ifndef ebrQueue_h
#define ebrQueue_h

#include <functional>
#include <queue>
#include <vector>

namespace ebr
{
namespace detail
{
struct HeapEntry
{
  double Key;
  int Id;
  int Stamp;
  bool operator>(const HeapEntry& o) const
  {
    if (Key != o.Key)
      return Key > o.Key;
    return Id > o.Id;
  }
};
using MinHeap = std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<HeapEntry>>;
} // namespace detail
} // namespace ebr

#endif
