#!/usr/bin/python3
"""plot_interferogram.py RUN_DIR -- the pictures of RUN_DIR/interferogram.h5
(`wetad interferogram CASE`, csrc/film/interferogram.h):

  RUN_DIR/interferogram/frame_NNNN.png   grey-scale frames, scale bar, time stamp
  RUN_DIR/interferogram/movie.mp4        through ffmpeg when it is installed,
                          or movie.gif   (an animated GIF, Pillow) otherwise
  RUN_DIR/interferogram/kymograph.png    I(d, t) along the kymograph line
  RUN_DIR/interferogram/stages.png       four frames side by side (README)

Grey scale: black is no reflection, white the brightest fringe the optics
can give (the file's `scale` attribute, 1.05 x the table's maximum), the
same for every frame, so frames compare.
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np
from PIL import Image, ImageDraw, ImageFont


def font(size):
    import matplotlib
    try:
        return ImageFont.truetype(os.path.join(matplotlib.get_data_path(), "fonts", "ttf", "DejaVuSans.ttf"), size)
    except OSError:
        return ImageFont.load_default()


def grey(frame):
    """uint16 (row 0 at the bottom) -> uint8 image (row 0 at the top)"""
    return np.flipud((frame.astype(np.float64) / 65535.0 * 255.0).round().clip(0, 255).astype(np.uint8))


def annotate(img8, t, pixel):
    im = Image.fromarray(img8).convert("RGB")
    d = ImageDraw.Draw(im)
    n = im.size[0]
    fnt = font(max(10, n // 36))
    bar_um = 50 if n * pixel * 1e6 > 150 else 10
    bar = int(round(bar_um * 1e-6 / pixel))
    y = im.size[1] - max(12, n // 25)
    x0 = max(8, n // 40)
    d.rectangle([x0, y, x0 + bar, y + max(3, n // 150)], fill=(255, 200, 0))
    d.text((x0, y - max(12, n // 28)), "%d \u00b5m" % bar_um, fill=(255, 200, 0), font=fnt)
    d.text((x0, max(4, n // 60)), "t = %.2f s" % t, fill=(255, 200, 0), font=fnt)
    return im


def main(argv):
    if len(argv) != 1:
        sys.exit("usage: plot_interferogram.py RUN_DIR")
    run = argv[0]
    src = os.path.join(run, "interferogram.h5")
    out = os.path.join(run, "interferogram")
    os.makedirs(out, exist_ok=True)
    with h5py.File(src, "r") as f:
        t = f["t"][:]
        frames = f["frames"]
        pixel = float(f.attrs["pixel_m"])
        scale = float(f.attrs["scale"])
        kym = f["kymograph"][:]
        kd = f["kymo_d"][:]
        kt = f["kymo_t"][:] if "kymo_t" in f else t
        nf = frames.shape[0]
        picks = sorted(set(int(round(q)) for q in np.linspace(0, nf - 1, 4)))
        stage_imgs = {}
        for k in range(nf):
            im = annotate(grey(frames[k]), t[k], pixel)
            tmp = os.path.join(out, ".frame_%04d.png" % k)
            im.save(tmp)
            os.replace(tmp, os.path.join(out, "frame_%04d.png" % k))
            if k in picks:
                stage_imgs[k] = im
    # the movie
    movie = None
    if shutil.which("ffmpeg"):
        movie = os.path.join(out, "movie.mp4")
        cmd = ["ffmpeg", "-y", "-loglevel", "error", "-framerate", "10", "-i", os.path.join(out, "frame_%04d.png"),
               "-pix_fmt", "yuv420p", "-vf", "scale=trunc(iw/2)*2:trunc(ih/2)*2", movie + ".tmp.mp4"]
        if subprocess.run(cmd).returncode == 0:
            os.replace(movie + ".tmp.mp4", movie)
        else:
            movie = None
    if movie is None:
        movie = os.path.join(out, "movie.gif")
        ims = [Image.open(os.path.join(out, "frame_%04d.png" % k)).convert("L").resize((502, 502)) for k in range(nf)]
        ims[0].save(movie + ".tmp.gif", save_all=True, append_images=ims[1:], duration=100, loop=0)
        os.replace(movie + ".tmp.gif", movie)
    # the kymograph and the stages, with matplotlib
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.pcolormesh(kd * 1e6, kt, kym / scale, cmap="gray", vmin=0, vmax=1, shading="nearest")
    ax.set_xlabel("distance from the centre along the line [um]")
    ax.set_ylabel("t [s]")
    ax.set_title("kymograph I(d, t) (synthetic, 450 nm)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, "kymograph.png.tmp.png"), dpi=150)
    os.replace(os.path.join(out, "kymograph.png.tmp.png"), os.path.join(out, "kymograph.png"))
    plt.close(fig)
    fig, axs = plt.subplots(1, len(picks), figsize=(3.2 * len(picks), 3.4))
    for a, k in zip(np.atleast_1d(axs), picks):
        a.imshow(np.asarray(stage_imgs[k]))
        a.set_axis_off()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "stages.png.tmp.png"), dpi=120)
    os.replace(os.path.join(out, "stages.png.tmp.png"), os.path.join(out, "stages.png"))
    plt.close(fig)
    print("interferogram: %d frames, %s, %s" % (nf, movie, os.path.join(out, "kymograph.png")))


if __name__ == "__main__":
    main(sys.argv[1:])
