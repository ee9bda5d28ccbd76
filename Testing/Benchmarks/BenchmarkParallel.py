"""Frame times of "NNS Volume" and ParaView's "Volume" (projected tetrahedra) under
`mpiexec -n N pvbatch`, N = 1, 2, 4, on the scene of the parallel tests
(Wrapping/ParaView/Testing/NNSParallelScene.py, a thresholded wavelet shell), as a table.

  python3 Testing/Benchmarks/BenchmarkParallel.py \
    build/lib/paraview-5.11/plugins/NNSVolume/NNSVolume.so [--extent E] [--frames K] [--ranks 1 2 4]

Needs an X display (sh Module/with-xvfb.sh ...).  Each frame moves the camera, so each one
sorts again; the time is the mean of K frames after the first (which prepares the cells).
More ranks than cores are oversubscribed (--oversubscribe).
"""
import argparse
import os
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "..", "Wrapping", "ParaView", "Testing", "NNSParallelScene.py")

parser = argparse.ArgumentParser()
parser.add_argument("plugin")
parser.add_argument("--extent", type=int, default=20)
parser.add_argument("--frames", type=int, default=10)
parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4])
args = parser.parse_args()


def frame_time(ranks, representation):
    output = os.path.join(tempfile.gettempdir(), "nnsvolume-benchmark-parallel.png")
    command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
               "-n", str(ranks), "pvbatch", "--force-offscreen-rendering", SCENE, args.plugin,
               output, "--frames", str(args.frames), "--extent", str(args.extent),
               "--representation", representation]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    line = [l for l in out.splitlines() if l.startswith("frame ")][0]
    return float(line.split()[1]), line.split(", ")[1] if ", " in line else None


rows = []
cells = None
first = None
for ranks in args.ranks:
    nns, counted = frame_time(ranks, "NNS Volume")
    stock, _ = frame_time(ranks, "Volume")
    cells = cells or counted
    first = first or nns
    rows.append(f"| {ranks} | {nns:.3f} | {stock:.3f} | {nns / stock:.2f}x | {first / nns:.2f}x |")
print(f"wavelet extent {args.extent} ({cells or '?'}), {args.frames} frames, "
      f"{os.cpu_count()} cores")
print("| ranks | NNS Volume (s/frame) | Volume, projected tetra (s/frame) | NNS / Volume "
      "| NNS speed-up over 1 rank |")
print("|---|---|---|---|---|")
print("\n".join(rows))
