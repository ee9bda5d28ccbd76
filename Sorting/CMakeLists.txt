# The sort's private classes (namespace nnsvolume, one concept per file): compiled once into
# an object library that the module's library and the unit tests both link.
set(private_classes
  vtkNNSBoundaryFaces
  vtkNNSBoundaryTree
  vtkNNSCandidatePairs
  vtkNNSCellChecks
  vtkNNSCellDefect
  vtkNNSCellShape
  vtkNNSConvexCells
  vtkNNSConvexPolygon
  vtkNNSCycleBreaking
  vtkNNSExteriorCycles
  vtkNNSExteriorGraphOrder
  vtkNNSExteriorSpace
  vtkNNSFacePlanes
  vtkNNSFaceRelations
  vtkNNSGraphOrder
  vtkNNSListOrder
  vtkNNSNearestFirst
  vtkNNSPairTests
  vtkNNSPairVerdicts
  vtkNNSPolyhedronFaces
  vtkNNSRelationThenDepth
  vtkNNSScreenBins
  vtkNNSScreenHulls
  vtkNNSScreenView
  vtkNNSSeparatingPlane
  vtkNNSSharedFaces
  vtkNNSSpatialOrder
  vtkNNSTreeLeaves)

set(private_sources)
set(private_headers)
foreach (class IN LISTS private_classes)
  list(APPEND private_sources "${class}.cxx")
  list(APPEND private_headers "${class}.h")
endforeach ()
# Private headers with no source of their own.
list(APPEND private_headers
  vtkNNSComponentWalker.h
  vtkNNSCompressedRows.h
  vtkNNSOrderingStatistics.h
  vtkNNSOrderings.h
  vtkNNSPhaseTimer.h
  vtkNNSScreenDepth.h)

nnsvolume_add_private_objects(NNSVolumeSortingPrivate
  EXPORT_DEFINE Sorting_EXPORTS
  SOURCES ${private_sources}
  LINK
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonExecutionModel
    VTK::CommonMath
    VTK::CommonSystem
    VTK::CommonTransforms
    VTK::RenderingCore)

vtk_module_add_module(NNSVolume::Sorting
  CLASSES
    vtkNNSPistonSource
    vtkNNSVisibilityOrder
    vtkNNSVisibilitySort
  SOURCES
    $<TARGET_OBJECTS:NNSVolumeSortingPrivate>
  PRIVATE_HEADERS
    ${private_headers})
