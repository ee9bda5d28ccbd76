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

vtk_module_add_module(NNSVolume::Rendering
  CLASSES
    vtkNNSProjectedTetrahedraMapper
  SOURCES
    vtkNNSCellTetrahedra.cxx
    vtkNNSTetrahedronProjection.cxx
    ${shader_sources}
  PRIVATE_HEADERS
    vtkNNSCellTetrahedra.h
    vtkNNSRayIntegral.h
    vtkNNSTetrahedronProjection.h
    ${shader_headers})
