// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file   vtkNNSPhaseTimer.h
 * @brief  Seconds per phase of GraphOrder, kept in the ordering's statistics (private).
 */

#ifndef vtkNNSPhaseTimer_h
#define vtkNNSPhaseTimer_h

#include "vtkNNSOrderingStatistics.h"

#include "vtkLogger.h"
#include "vtkTimerLog.h"

namespace nnsvolume
{

/// Seconds per phase of GraphOrder, in the order the phases run: kept in the statistics
/// (vtkNNSVisibilitySort::GetPhaseTime) and logged at vtkLogger's TRACE verbosity.
class PhaseTimer
{
public:
  explicit PhaseTimer(OrderingStatistics& statistics)
    : Statistics(statistics)
    , Last(vtkTimerLog::GetUniversalTime())
  {
  }

  /// The time since the last mark (or the timer's making) is the phase's.
  void Mark(const char* phase)
  {
    const double now = vtkTimerLog::GetUniversalTime();
    this->Statistics.Phases.emplace_back(phase, now - this->Last);
    vtkLogF(TRACE, "vtkNNSVisibilitySort phase %s: %.6f s", phase, now - this->Last);
    this->Last = now;
  }

private:
  OrderingStatistics& Statistics;
  double Last;
};

}

#endif
