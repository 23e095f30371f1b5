#!/usr/bin/env python3
"""An example TraX tracker in Python: normalised cross-correlation template matching.

On the first frame it cuts out the target as a grey template; on every later frame it searches
a window around the last position with OpenCV's matchTemplate (TM_CCOEFF_NORMED) and reports
the best match, with the correlation as its confidence, or the target absent when the best
correlation is below THRESHOLD. It reads the depth at the box centre to show how depth arrives
and reports it as a diagnostic. It takes images as files or as raw pixels, whichever the client
sends. Run it through rgbdbench with a config entry such as

  {"name": "NCC (Python)", "plugin": "trax", "type": "trax",
   "parameters": {"command": ["python3", "python/examples/ncc_tracker.py"]}}

Needs python3-opencv (Debian), which brings numpy.
"""
import os
import sys

import cv2
import numpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import rgbdbench_trax as trax  # noqa: E402

SEARCH_RADIUS_PX = 20
THRESHOLD = 0.2


def grey(image):
    """The colour channel as a grey uint8 array, whatever format it came in."""
    if image.kind == "path":
        return cv2.imread(image.path, cv2.IMREAD_GRAYSCALE)
    if image.kind == "memory":
        return cv2.cvtColor(image.array(), cv2.COLOR_RGB2GRAY)
    return cv2.imdecode(numpy.frombuffer(image.data, numpy.uint8), cv2.IMREAD_GRAYSCALE)


def depth(image):
    """The depth channel as uint16 millimetres."""
    if image.kind == "path":
        return cv2.imread(image.path, cv2.IMREAD_UNCHANGED)
    if image.kind == "memory":
        return image.array()
    return cv2.imdecode(numpy.frombuffer(image.data, numpy.uint8), cv2.IMREAD_UNCHANGED)


def main():
    with trax.Server(channels=["color", "depth"], image_formats=["path", "memory", "buffer"],
                     name="ncc_python", identifier="rgbdbench example 1.0") as server:
        template, x, y, w, h = None, 0, 0, 0, 0
        while True:
            request = server.wait()
            if request.type == "quit":
                return
            image = grey(request.images["color"])
            if request.type == "initialize":
                x, y, w, h = request.region.bounds()
                x0, y0 = max(int(round(x)), 0), max(int(round(y)), 0)
                template = image[y0:int(round(y + h)), x0:int(round(x + w))]
                x, y = x0, y0
                server.status((x, y, w, h), {"confidence": 1.0})
                continue
            r = SEARCH_RADIUS_PX
            left, top = max(int(x) - r, 0), max(int(y) - r, 0)
            window = image[top:int(y) + template.shape[0] + r, left:int(x) + template.shape[1] + r]
            score = -1.0
            if window.shape[0] >= template.shape[0] and window.shape[1] >= template.shape[1]:
                scores = cv2.matchTemplate(window, template, cv2.TM_CCOEFF_NORMED)
                _, score, _, best = cv2.minMaxLoc(scores)
                if score >= THRESHOLD:
                    x, y = left + best[0], top + best[1]
            d = depth(request.images["depth"])
            cx, cy = min(int(x + w / 2), d.shape[1] - 1), min(int(y + h / 2), d.shape[0] - 1)
            present = score >= THRESHOLD
            server.status((x, y, w, h) if present else None,
                          {"confidence": float(score), "centre_depth_mm": int(d[cy, cx])})


if __name__ == "__main__":
    main()
