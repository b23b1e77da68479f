#!/usr/bin/env python3
"""Runs rviz on a private Xvfb display with Mesa's software GL and takes screenshots of it.

As a module: HeadlessRviz (start, capture, stop) and the pixel helpers the rviz test uses.
As a program: headless_rviz.py CONFIG OUTPUT.png [--wait S] [--size WxH] [--render-area] [--width W]
renders CONFIG (a ROS master must be running) and writes the screenshot.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

ROSCONSOLE_DEBUG = "log4j.logger.ros.gafro_rviz_plugins=DEBUG\n"


class HeadlessRviz:
    """rviz -d config on its own X server. The log holds rviz's output (and the displays' debug lines)."""

    def __init__(self, config, width=1024, height=768, debug=True):
        self.config = config
        self.width = width
        self.height = height
        self.debug = debug
        self.xvfb = None
        self.rviz = None
        self.display = None
        self.directory = tempfile.mkdtemp(prefix="gafro_rviz_")
        self.log_path = os.path.join(self.directory, "rviz.log")

    def __enter__(self):
        self.start()
        return self

    def __exit__(self, *args):
        self.stop()

    def start(self):
        # -displayfd: Xvfb picks a free display number and writes it to the pipe when it is ready.
        read_end, write_end = os.pipe()
        self.xvfb = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_end), "-screen", "0", "%dx%dx24" % (self.width, self.height), "-nolisten", "tcp"],
            pass_fds=(write_end,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        number = b""
        with os.fdopen(read_end, "rb") as pipe:
            while not number.endswith(b"\n"):
                chunk = pipe.read(1)
                if not chunk:
                    raise RuntimeError("Xvfb exited before it reported its display")
                number += chunk
        self.display = ":" + number.decode().strip()
        # rosconsole writes to a file in blocks unless told to flush each line: the test reads the log live.
        env = dict(os.environ, DISPLAY=self.display, LIBGL_ALWAYS_SOFTWARE="1", ROSCONSOLE_STDOUT_LINE_BUFFERED="1")
        if self.debug:
            console = os.path.join(self.directory, "rosconsole.config")
            with open(console, "w") as f:
                f.write(ROSCONSOLE_DEBUG)
            env["ROSCONSOLE_CONFIG_FILE"] = console
        self.log = open(self.log_path, "wb")
        self.rviz = subprocess.Popen(["rviz", "-d", self.config], env=env, stdout=self.log, stderr=subprocess.STDOUT)

    def alive(self):
        return self.rviz is not None and self.rviz.poll() is None

    def log_text(self):
        self.log.flush()
        with open(self.log_path, "rb") as f:
            return f.read().decode(errors="replace")

    def capture(self, path=None):
        """The screen as (width, height, rows of RGB bytes); also written to path (any ImageMagick format)."""
        data = subprocess.run(["import", "-display", self.display, "-window", "root", "-depth", "8", "ppm:-"],
                              check=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL).stdout
        if path:
            subprocess.run(["convert", "ppm:-", path], input=data, check=True)
        return read_ppm(data)

    def stop(self):
        for process in (self.rviz, self.xvfb):
            if process is not None and process.poll() is None:
                process.terminate()
                try:
                    process.wait(timeout=10)
                except subprocess.TimeoutExpired:
                    process.kill()
                    process.wait()
        if getattr(self, "log", None):
            self.log.close()


def read_ppm(data):
    """A binary PPM (P6, maxval 255) as (width, height, bytes)."""
    fields = []
    position = 0
    while len(fields) < 4:
        while data[position:position + 1].isspace():
            position += 1
        if data[position:position + 1] == b"#":
            position = data.index(b"\n", position)
            continue
        end = position
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[position:end])
        position = end
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise ValueError("expected an 8-bit binary PPM, got %r maxval %r" % (fields[0], fields[3]))
    width, height = int(fields[1]), int(fields[2])
    return width, height, data[position + 1:position + 1 + 3 * width * height]


def render_area(width, height, data, background=(48, 48, 48)):
    """The render panel in a screenshot: the rows and columns mostly of rviz's background colour,
    as (x0, x1, y0, y1), inclusive."""
    import numpy
    pixels = numpy.frombuffer(data, dtype=numpy.uint8).reshape(height, width, 3).astype(int)
    mask = numpy.all(numpy.abs(pixels - numpy.array(background)) <= 1, axis=2)
    rows = numpy.nonzero(mask.mean(axis=1) > 0.5)[0]
    columns = numpy.nonzero(mask.mean(axis=0) > 0.5)[0]
    if len(rows) == 0 or len(columns) == 0:
        raise RuntimeError("no render area of the background colour %s in the screenshot" % (background,))
    return columns.min(), columns.max(), rows.min(), rows.max()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("config")
    parser.add_argument("output")
    parser.add_argument("--wait", type=float, default=10.0, help="seconds between rviz's start and the screenshot")
    parser.add_argument("--size", default="1024x768")
    parser.add_argument("--render-area", action="store_true", help="keep only rviz's render panel")
    parser.add_argument("--width", type=int, help="scale the image to this width")
    args = parser.parse_args()
    width, height = (int(v) for v in args.size.split("x"))
    with HeadlessRviz(os.path.abspath(args.config), width, height, debug=False) as rviz:
        time.sleep(args.wait)
        if not rviz.alive():
            sys.stderr.write(rviz.log_text())
            sys.exit("rviz exited early")
        raw = os.path.join(rviz.directory, "shot.png")
        shot = rviz.capture(raw)
        command = ["convert", raw]
        if args.render_area:
            x0, x1, y0, y1 = render_area(*shot)
            command += ["-crop", "%dx%d+%d+%d" % (x1 - x0 + 1, y1 - y0 + 1, x0, y0), "+repage"]
        if args.width:
            command += ["-resize", "%dx" % args.width]
        subprocess.run(command + ["-strip", args.output], check=True)


if __name__ == "__main__":
    main()
