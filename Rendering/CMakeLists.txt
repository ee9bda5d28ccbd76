# The shaders are .glsl files, turned into C strings at build time (as VTK's
# Rendering/VolumeOpenGL2 does); each gives a header declaring `const char* <file name>`.
set(shader_files
  glsl/vtkNNSAverageTransparency.glsl
  glsl/vtkNNSFragmentFS.glsl
  glsl/vtkNNSFragmentVS.glsl
  glsl/vtkNNSLinearSegment.glsl
  glsl/vtkNNSPaperFS.glsl
  glsl/vtkNNSPaperVS.glsl
  glsl/vtkNNSPreIntegratedFS.glsl)
set(shader_sources)
set(shader_headers)
foreach (shader_file IN LISTS shader_files)
  vtk_encode_string(
    INPUT         "${shader_file}"
    EXPORT_SYMBOL "NNSVOLUMERENDERING_NO_EXPORT"
    EXPORT_HEADER "NNSVolumeRenderingModule.h"
    HEADER_OUTPUT header
    SOURCE_OUTPUT source)
  list(APPEND shader_sources "${source}")
  list(APPEND shader_headers "${header}")
endforeach ()

# The renderer's private classes with no GL in them (namespace nnsvolume, one concept per
# file): compiled once into an object library that the module's library and the unit tests
# both link.  Header-only ones are listed in private_headers alone.
set(private_classes
  vtkNNSCellTetrahedra
  vtkNNSCurvedCells
  vtkNNSLatticeDomain
  vtkNNSFanBuilder
  vtkNNSOpacityTable
  vtkNNSPreIntegrationTable
  vtkNNSScalarColors
  vtkNNSSegmentTable
  vtkNNSTetrahedronProjection
  vtkNNSViewPoints)
set(private_headers
  vtkNNSRayIntegral.h)

set(private_sources)
foreach (class IN LISTS private_classes)
  list(APPEND private_sources "${class}.cxx")
  list(APPEND private_headers "${class}.h")
endforeach ()

nnsvolume_add_private_objects(NNSVolumeRenderingPrivate
  EXPORT_DEFINE Rendering_EXPORTS
  SOURCES ${private_sources}
  LINK
    NNSVolume::Sorting
    VTK::CommonCore
    VTK::CommonDataModel
    VTK::CommonMath
    VTK::CommonSystem
    VTK::RenderingCore
    VTK::RenderingVolume)

vtk_module_add_module(NNSVolume::Rendering
  CLASSES
    vtkNNSProjectedTetrahedraMapper
  SOURCES
    $<TARGET_OBJECTS:NNSVolumeRenderingPrivate>
    ${shader_sources}
  PRIVATE_HEADERS
    ${private_headers}
    ${shader_headers})
