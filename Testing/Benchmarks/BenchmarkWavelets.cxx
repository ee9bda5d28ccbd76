// SPDX-License-Identifier: BSD-3-Clause
// Writes the benchmarks' tetrahedralised wavelets as .vtu files, so that `make bench` builds
// them once and the benchmark programs read them (--wavelet-dir).  A file that is already
// there is kept: run_benchmarks.py empties the folder when this program or the wavelet code
// changes.
//
//   NNSVolumeBenchmarkWavelets --out DIR [--max-cells N] [--size M ...] [--force]
#include "NNSBenchmarkData.h"
#include "NNSBenchmarkOptions.h"

#include "vtkTimerLog.h"
#include "vtkXMLUnstructuredGridWriter.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

namespace
{
bool WriteWavelet(const std::string& dir, int m)
{
  const std::string path = nnsbenchmark::WaveletPath(dir, m);
  // Written under another name first, so that an interrupted run leaves no partial file
  // behind that a later run would keep.
  const std::string partial = path + ".partial";
  const double start = vtkTimerLog::GetUniversalTime();
  auto grid = nnsbenchmark::MakeWavelet(m);
  vtkNew<vtkXMLUnstructuredGridWriter> writer;
  writer->SetFileName(partial.c_str());
  writer->SetInputData(grid);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  // LZ4: the files are read at every run, and LZ4 reads back several times faster than zlib.
  writer->SetCompressorTypeToLZ4();
  writer->SetHeaderTypeToUInt64();
  if (!writer->Write() || std::rename(partial.c_str(), path.c_str()) != 0)
  {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::remove(partial.c_str());
    return false;
  }
  std::printf("wrote %s: %lld tetrahedra, %.1f s\n", path.c_str(),
    static_cast<long long>(grid->GetNumberOfCells()), vtkTimerLog::GetUniversalTime() - start);
  return true;
}
}

int main(int argc, char* argv[])
{
  std::string out;
  double maxCells = 1.0e6;
  std::vector<std::string> sizes;
  bool force = false;
  nnsbenchmark::Options options("NNSVolumeBenchmarkWavelets",
    "Writes DIR/wavelet-M.vtu (5 M^3 tetrahedra) for every wavelet size the benchmark programs\n"
    "use up to --max-cells, or for the sizes given with --size.  Files already there are kept.");
  options.String("--out", &out, "DIR", "the folder to write to (required)");
  options.Double("--max-cells", &maxCells, "N", "the benchmarks' sizes up to N tetrahedra");
  options.Strings("--size", &sizes, "M", "write this size instead (repeatable)");
  options.Flag("--force", &force, "write the files again even where they exist");
  int status = 0;
  if (!options.Parse(argc, argv, status))
  {
    return status;
  }
  if (out.empty())
  {
    std::fprintf(stderr, "NNSVolumeBenchmarkWavelets: --out DIR is required (see --help)\n");
    return 2;
  }
  mkdir(out.c_str(), 0777); // one level; an existing folder is fine

  std::set<int> wanted;
  for (const std::string& size : sizes)
  {
    wanted.insert(std::max(2, std::atoi(size.c_str())));
  }
  if (sizes.empty())
  {
    for (const auto* list : { &nnsbenchmark::SortWaveletSizes, &nnsbenchmark::RenderWaveletSizes })
    {
      for (int m : *list)
      {
        if (nnsbenchmark::WaveletCells(m) <= maxCells * 1.01)
        {
          wanted.insert(m);
        }
      }
    }
    if (nnsbenchmark::WaveletCells(nnsbenchmark::MemoryWaveletSize) <= maxCells * 1.01)
    {
      wanted.insert(nnsbenchmark::MemoryWaveletSize);
    }
  }
  for (int m : wanted)
  {
    const std::string path = nnsbenchmark::WaveletPath(out, m);
    if (!force && nnsbenchmark::FileExists(path))
    {
      std::printf("kept %s\n", path.c_str());
      continue;
    }
    if (!WriteWavelet(out, m))
    {
      return 1;
    }
  }
  return 0;
}
