"""xdmf_out.py -- atomic XDMF + HDF5 output through meshio, for the
ParaView exports (fields_xdmf.py, electro_post.py, pillar_post.py,
plot_dewet3d.py, plot_thread.py).

    with xdmf_out.writing(run_dir) as tmp:       # cwd is run_dir inside
        meshio.write(tmp + ".xdmf", mesh)        # or TimeSeriesWriter(tmp + ".xdmf")

meshio writes the .h5 beside the .xdmf in the current directory, under
the .xdmf's base name; on success both are renamed to NAME.xdmf / NAME.h5
(the .xdmf's reference to its .h5 rewritten), so a reader never sees a
half-written pair."""
import contextlib
import os


@contextlib.contextmanager
def writing(run_dir, name="fields"):
    tmp = name + ".tmp"
    cwd = os.getcwd()
    os.chdir(run_dir)
    try:
        yield tmp
        os.rename(tmp + ".h5", name + ".h5")
        with open(tmp + ".xdmf") as f:
            txt = f.read().replace(tmp + ".h5", name + ".h5")
        with open(name + ".xdmf.part", "w") as f:
            f.write(txt)
        os.rename(name + ".xdmf.part", name + ".xdmf")
        os.unlink(tmp + ".xdmf")
    finally:
        os.chdir(cwd)
