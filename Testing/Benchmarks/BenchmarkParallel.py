"""Frame times of "NNS Volume" and ParaView's "Volume" (projected tetrahedra) under
`mpiexec -n N pvbatch`, on the scene of the parallel tests
(Wrapping/ParaView/Testing/NNSParallelScene.py, a thresholded wavelet shell), as a table.

  sh Module/with-xvfb.sh /usr/bin/python3 Testing/Benchmarks/BenchmarkParallel.py \\
    --plugin build/lib/paraview-5.11/plugins/NNSVolume/NNSVolume.so \\
    [--extent E] [--frames K] [--ranks 1 2 4]

Needs an X display.  Each frame moves the camera, so each one sorts again; the time is the mean
of K frames after the first (which prepares the cells).  More ranks than cores are
oversubscribed (--oversubscribe).
"""
import argparse
import os
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = os.path.join(HERE, "..", "..", "Wrapping", "ParaView", "Testing", "NNSParallelScene.py")


def parse_args(argv):
    parser = argparse.ArgumentParser(
        description=__doc__.split("\n\n")[0].replace("\n", " "))
    parser.add_argument("--plugin", required=True, metavar="PATH",
                        help="the NNS Volume plugin (NNSVolume.so) to load")
    parser.add_argument("--extent", type=int, default=20, metavar="E",
                        help="the wavelet's extent -E..E (default %(default)s: 150,036 tetrahedra)")
    parser.add_argument("--frames", type=int, default=10, metavar="K",
                        help="frames timed after the first (default %(default)s)")
    parser.add_argument("--ranks", type=int, nargs="+", default=[1, 2, 4], metavar="N",
                        help="the numbers of MPI ranks to run (default 1 2 4)")
    parser.add_argument("--image", metavar="PNG",
                        help="where pvbatch writes the scene's picture (default: a temporary "
                             "folder, removed afterwards)")
    return parser.parse_args(argv)


def frame_time(args, image, ranks, representation):
    command = ["mpiexec", "--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
               "-n", str(ranks), "pvbatch", "--force-offscreen-rendering", SCENE, args.plugin,
               image, "--frames", str(args.frames), "--extent", str(args.extent),
               "--representation", representation]
    out = subprocess.run(command, capture_output=True, text=True, check=True).stdout
    line = [l for l in out.splitlines() if l.startswith("frame ")][0]
    return float(line.split()[1]), line.split(", ")[1] if ", " in line else None


def main(argv):
    args = parse_args(argv)
    with tempfile.TemporaryDirectory() as scratch:
        image = args.image or os.path.join(scratch, "nnsvolume-benchmark-parallel.png")
        rows = []
        cells = None
        first = None
        for ranks in args.ranks:
            nns, counted = frame_time(args, image, ranks, "NNS Volume")
            stock, _ = frame_time(args, image, ranks, "Volume")
            cells = cells or counted
            first = first or nns
            rows.append(f"| {ranks} | {nns:.3f} | {stock:.3f} | {nns / stock:.2f} "
                        f"| {first / nns:.2f} |")
    print(f"wavelet extent {args.extent} ({cells or '?'}), {args.frames} frames, "
          f"{os.cpu_count()} cores\n")
    print("| ranks | NNS Volume s/frame | Volume, projected tetra s/frame | NNS / Volume "
          "| NNS speed-up over the first row |")
    print("|---:|---:|---:|---:|---:|")
    print("\n".join(rows))


if __name__ == "__main__":
    main(sys.argv[1:])
