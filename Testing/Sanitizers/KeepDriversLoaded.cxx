// SPDX-License-Identifier: BSD-3-Clause
// Linked into the C++ rendering tests of a sanitizer build (NNSVOLUME_SANITIZE) only.
//
// Mesa's DRI driver (llvmpipe's swrast_dri.so) keeps a few small allocations made during
// glBlitFramebuffer in its own globals and is unloaded (dlclose) when the X display closes,
// before LeakSanitizer looks at the heap at exit: those blocks are then reachable from
// nowhere and reported as leaked, from "<unknown module>" (two 56-byte callocs in every
// rendering test; VTK's own vtkOpenGLProjectedTetrahedraMapper alone shows them too).
// Loading the driver once more with RTLD_NODELETE keeps it mapped until the process ends,
// so that its globals still hold those blocks and nothing is reported: no suppression is
// needed, and a real leak of ours is still found.
#include <dlfcn.h>

namespace
{
struct KeepDriversLoaded
{
  KeepDriversLoaded()
  {
    // Not an error when missing: then there is nothing to keep.
    dlopen(NNSVOLUME_DRI_DRIVER, RTLD_LAZY | RTLD_LOCAL | RTLD_NODELETE);
  }
} keepDriversLoaded;
}
