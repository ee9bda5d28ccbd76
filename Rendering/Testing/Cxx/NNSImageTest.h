// SPDX-License-Identifier: BSD-3-Clause
// The image check of NNSVolume's rendering tests.
//
// vtkRegressionTestImage forgives any pixel whose colour differs by less than
// vtkImageDifference's threshold (105 summed over R, G and B), which hides a wrong
// compositing order on translucent volumes.  Every render here runs on Mesa's llvmpipe,
// which is deterministic, so after VTK's own comparison the picture is also compared pixel
// by pixel with the baseline: a pixel differs when a channel is off by more than
// ChannelTolerance, and the test fails when more than PixelFraction of the pixels differ.
#ifndef NNSImageTest_h
#define NNSImageTest_h

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkTesting.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <cstdio>
#include <cstdlib>

namespace nnstest
{
constexpr int ChannelTolerance = 12;
constexpr double PixelFraction = 0.002;

// Fraction of pixels of the window that differ from the PNG at `path`; 1 when the sizes
// differ or the PNG cannot be read.
inline double DifferingPixelFraction(vtkRenderWindow* window, const char* path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkNew<vtkPNGReader> reader;
  if (!path || !reader->CanReadFile(path))
  {
    return 1.0;
  }
  reader->SetFileName(path);
  reader->Update();
  vtkImageData* test = grab->GetOutput();
  vtkImageData* valid = reader->GetOutput();
  int td[3], vd[3];
  test->GetDimensions(td);
  valid->GetDimensions(vd);
  if (td[0] != vd[0] || td[1] != vd[1] || valid->GetNumberOfScalarComponents() < 3)
  {
    return 1.0;
  }
  auto* t = vtkUnsignedCharArray::SafeDownCast(test->GetPointData()->GetScalars());
  auto* v = vtkUnsignedCharArray::SafeDownCast(valid->GetPointData()->GetScalars());
  if (!t || !v)
  {
    return 1.0;
  }
  const int tc = t->GetNumberOfComponents(), vc = v->GetNumberOfComponents();
  const vtkIdType n = static_cast<vtkIdType>(td[0]) * td[1];
  vtkIdType differing = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (std::abs(int(t->GetValue(i * tc + c)) - int(v->GetValue(i * vc + c))) > ChannelTolerance)
      {
        ++differing;
        break;
      }
    }
  }
  return static_cast<double>(differing) / static_cast<double>(n);
}

// vtkRegressionTestImage, then the strict comparison.  Returns a vtkTesting result code.
inline int RegressionTestImage(vtkRenderWindow* window, int argc, char* argv[])
{
  const int result = vtkRegressionTestImage(window);
  if (result != vtkTesting::PASSED)
  {
    return result;
  }
  vtkNew<vtkTesting> testing;
  testing->AddArguments(argc, argv);
  if (!testing->IsValidImageSpecified())
  {
    return result;
  }
  const double fraction = DifferingPixelFraction(window, testing->GetValidImageFileName());
  if (fraction > PixelFraction)
  {
    std::printf("Failed Image Test (strict): %.3f%% of the pixels differ from %s by more than "
                "%d in a channel (at most %.3f%% may)\n",
      100.0 * fraction, testing->GetValidImageFileName(), ChannelTolerance, 100.0 * PixelFraction);
    return vtkTesting::FAILED;
  }
  return result;
}
}

#endif
