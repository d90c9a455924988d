"""run_notebook.py NOTEBOOK OUT_DIR: executes a notebook with nbclient (kernel python3) in OUT_DIR,
saves the executed copy there and checks the figure it saves (damping_sweep_fig3.png)."""
import os
import pathlib
import sys
import time

import nbclient
import nbformat


def main():
    notebook, out = pathlib.Path(sys.argv[1]).resolve(), pathlib.Path(sys.argv[2]).resolve()
    out.mkdir(parents=True, exist_ok=True)
    figure = out / "damping_sweep_fig3.png"
    if figure.exists():
        figure.unlink()
    nb = nbformat.read(notebook, as_version=4)
    env_source = os.environ.setdefault("MVDC_SOURCE_DIR", str(pathlib.Path(__file__).resolve().parents[2]))
    t0 = time.perf_counter()
    nbclient.NotebookClient(nb, timeout=240, kernel_name="python3", resources={"metadata": {"path": str(out)}}).execute()
    nbformat.write(nb, out / notebook.name)
    seconds = time.perf_counter() - t0
    data = figure.read_bytes()
    if not data.startswith(b"\x89PNG\r\n\x1a\n") or len(data) < 20000:
        print(f"FAILED: {figure} is not a whole PNG figure ({len(data)} bytes)", file=sys.stderr)
        return 1
    print(f"{notebook.name}: executed in {seconds:.1f} s (sources from {env_source}); figure {figure} ({len(data)} bytes)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
